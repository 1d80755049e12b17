#!/usr/bin/env bash
# Benchmarks a model with the harness: FAUST_r and FAUST_a (all test pairs), the TOSCA
# humans (david, michael, victoria, within class), FAUST_r with every shape randomly
# rotated, and the time split of one FAUST_r pair. Reports go to OUTDIR. Every report holds the
# refined maps' figures and the raw (nearest-neighbour) maps' beside them.
#   scripts/run_sgsoft_benchmarks.sh [BUILD_DIR] [DATA_DIR] [MODEL] [OUTDIR] [SGSOFT_EVAL_OPTIONS...]
# (e.g. --zoomout 16 128 32 for the larger refinement basis).
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
model=${3:-models/human.sgsoft}
out=${4:-$build/benchmarks}
mkdir -p "$out"
eval=("$build/apps/sgsoft_eval" --method sgsoft --model "$model" "${@:5}")
"${eval[@]}" --dataset "$data/FAUST_r" --dataset "$data/FAUST_a" --report "$out/sgsoft_faust.json"
"${eval[@]}" --dataset "$data/TOSCA_Isometric" --classes david,michael,victoria --report "$out/sgsoft_tosca_humans.json"
"${eval[@]}" --dataset "$data/FAUST_r" --random-rotation 17 --report "$out/sgsoft_faust_rotated.json"
"$build/bench/time_pair" "$data/FAUST_r/vtx_5k/tr_reg_080.off" "$data/FAUST_r/vtx_5k/tr_reg_081.off" \
  --model "$model" --repeat 7 | tee "$out/sgsoft_time_pair.txt"
cat "$out"/sgsoft_*.md
