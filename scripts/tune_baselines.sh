#!/usr/bin/env bash
# Chooses the FPFH and SHOT support radii (in units of sqrt(area)) on FAUST_r
# TRAINING pairs only (shapes 000-079; test shapes 080-099 are never touched).
# Prints one line per (method, radius) with the mean geodesic error x100.
#   scripts/tune_baselines.sh [BUILD_DIR] [DATA_DIR] [PAIRS]
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
pairs=${3:-20}
for method in fpfh shot; do
  for radius in 0.03 0.05 0.07 0.10 0.15 0.20; do
    err=$("$build/apps/sgsoft_eval" --method "$method" --raw --dataset "$data/FAUST_r" --split train \
           --pairs "$pairs" --radius "$radius" --quiet | awk -F'|' '/FAUST_r/ {print $5}')
    echo "$method radius $radius: mean error x100 on $pairs training pairs =$err"
  done
done
