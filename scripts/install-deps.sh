#!/usr/bin/env bash
# Installs every Debian package pcl_sgsoft needs to build, test and run.
# Non-interactive and idempotent: packages already present are skipped by apt.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libpcl-dev          # PCL 1.13: features, registration, IO, kd-tree
  libcgal-dev         # CGAL 5.5: heat method geodesics, remeshing
  libeigen3-dev libspectra-dev
  libvtk9-dev         # visualisation (pulled by PCL too)
  libtorch-dev        # LibTorch 1.13 CPU
  libopenblas0-pthread # without it LibTorch uses reference BLAS (~6x slower)
  libblas-dev         # cblas.h; the BLAS it links resolves to OpenBLAS through the alternatives
  libflann-dev libboost-all-dev
  nlohmann-json3-dev  # reports and model configuration
  libcli11-dev        # the apps' command lines
  libfaiss-dev        # sgsoft_index: nearest descriptors across a repository
  liblzf-dev          # binary_compressed PCD files (without PCL's io library and its VTK)
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  xvfb xauth
  time                # /usr/bin/time: peak memory in the benchmark scripts
  jq                  # scripts/run_ablations.sh: configuration variants and its table
  libopenmpi-dev      # VTK 9.1's CMake config needs MPI::MPI_C
  clang libclang-rt-dev libomp-dev # the sanitizer and fuzzing build (scripts/sanitize-test.sh, scripts/fuzz.sh)
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
