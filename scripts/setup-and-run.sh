#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs the main job: for now the
# benchmark harness with the FPFH baseline on a few FAUST_r test pairs (the
# learned matcher replaces it once its model ships).
#   scripts/setup-and-run.sh [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
build/apps/sgsoft_eval --method fpfh --dataset "$data/FAUST_r" --pairs 5 --report build/main-job/report.json
