#!/usr/bin/env bash
# Runs the baselines (PCL FPFH and SHOT; HKS and WKS) on every benchmark set with all test pairs and
# writes one report per method into OUTDIR (JSON, Markdown table, PNG curves).
#   scripts/run_baselines.sh [BUILD_DIR] [DATA_DIR] [OUTDIR]
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
out=${3:-$build/benchmarks}
mkdir -p "$out"
for method in fpfh shot hks wks; do
  "$build/apps/sgsoft_eval" --method "$method" --raw \
    --dataset "$data/FAUST_r" --dataset "$data/FAUST_a" --dataset "$data/TOSCA_Isometric" \
    --report "$out/$method.json"
done
cat "$out"/*.md
