#!/usr/bin/env bash
# The ablation table (the paper's Table 2 as it applies here). Short runs of one configuration
# (configs/ablation.json: the default model's FAUST_r data and network, 3000 steps from scratch),
# each with one part of the method taken out, all on the same budget and each with two seeds
# (runs this short differ by chance: see docs/BENCHMARKS.md); then each model on an evenly spaced
# subset of the FAUST_r test pairs and of the TOSCA human pairs (where maps flip) through
# sgsoft_eval (refined maps, the raw ones beside them). "Without refinement" is the full runs' raw
# maps; the left-right decision is the full runs again with --left-right. Nothing is chosen from
# these figures: the shipped models are not ablation runs.
#   scripts/run_ablations.sh [DATA] [WORK] [PAIRS]   (defaults ../shared/data, build/ablations, 100)
# Two runs at a time, one thread each; a finished run or evaluation is skipped when started
# again, and a killed run resumes from its checkpoints.
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
work=${2:-build/ablations}
pairs=${3:-100}
bin=build/apps
mkdir -p "$work"

# name | the row | jq filter applied to configs/ablation.json
variants=(
  "full|full method|."
  "no_soft_field|without S~ (InfoNCE on the hard anchor only)|.loss = \"hard\""
  "mse|MSE instead of contrastive (squared error between softmax(A / tau) and S~)|.loss = \"mse\""
  "no_grouping|without grouping (tokens from the centre vertices only)|.model.use_grouping = false"
  "no_geodesic_encoding|without geodesic encoding (no distance quantiles, no attention distance bias)|.model.use_geodesic_encoding = false"
  "no_symmetry_loss|without symmetry loss|.symmetry_loss = false"
)
seeds=(1 2)
run_name() { [ "$2" = 1 ] && echo "$1" || echo "$1_seed$2"; } # name, seed

train() { # run, jq filter, seed
  local run=$1 filter=$2 seed=$3
  [ -f "$work/$run/model.sgsoft" ] && return 0
  jq "$filter | .seed = $seed | .output = \"$work/$run/model.sgsoft\" | .checkpoint_dir = \"$work/$run\" | .threads = 1" \
    configs/ablation.json > "$work/$run.json"
  "$bin/sgsoft_train" "$work/$run.json" > "$work/$run.train.log" 2>&1
}

evaluate() { # run, report name, benchmark folder, sgsoft_eval options...
  local run=$1 report=$2 dataset=$3
  shift 3
  [ -f "$work/$report.md" ] && return 0
  "$bin/sgsoft_eval" --method sgsoft --model "$work/$run/model.sgsoft" --dataset "$data/$dataset" \
    --pairs "$pairs" --threads 1 --quiet --report "$work/$report" "$@" > "$work/$report.log" 2>&1
}

two_at_a_time() { # command per line on stdin
  xargs -d '\n' -P 2 -I CMD bash -c CMD
}

export -f train evaluate
export work data pairs bin
echo "run_ablations: training ${#variants[@]} x ${#seeds[@]} runs in $work ($(date -u '+%H:%M UTC'))"
for seed in "${seeds[@]}"; do
  for v in "${variants[@]}"; do
    IFS='|' read -r name _ filter <<< "$v"
    printf 'train %q %q %q\n' "$(run_name "$name" "$seed")" "$filter" "$seed"
  done
done | two_at_a_time
echo "run_ablations: evaluating on $pairs FAUST_r test pairs and $pairs TOSCA human pairs ($(date -u '+%H:%M UTC'))"
tosca=(TOSCA_Isometric --classes david,michael,victoria)
{
  for seed in "${seeds[@]}"; do
    for v in "${variants[@]}"; do
      IFS='|' read -r name _ _ <<< "$v"
      run=$(run_name "$name" "$seed")
      printf 'evaluate %q %q FAUST_r --no-left-right\n' "$run" "${run}_eval"
      printf 'evaluate %q %q %s --no-left-right\n' "$run" "${run}_tosca_eval" "${tosca[*]}"
    done
    run=$(run_name full "$seed")
    echo "evaluate $run ${run}_left_right_eval FAUST_r --left-right"
    echo "evaluate $run ${run}_left_right_tosca_eval ${tosca[*]} --left-right"
  done
} | two_at_a_time

field() { jq -r ".results[0].$2" "$work/$1"; }
validation_of() { # the training run's own validation (subject 7 onto the template)
  tr '\r' '\n' < "$work/$1.train.log" | grep -a '^trained' | tail -1 | sed -E 's/.*validation error x100 ([0-9.]+).*/\1/'
}
# "seed 1 / seed 2" of one figure: name, report suffix, jq field (or "flips", or "validation")
both() {
  local out=() run report
  for seed in "${seeds[@]}"; do
    run=$(run_name "$1" "$seed")
    report="$run$2"
    case $3 in
      flips) out+=("$(jq -r '.results[0].flip_rate * 1000 | round / 10 | tostring + "%"' "$work/$report")") ;;
      validation) out+=("$(printf '%.2f' "$(validation_of "$run")")") ;;
      *) out+=("$(printf '%.2f' "$(field "$report" "$3")")") ;;
    esac
  done
  local IFS=/
  echo "${out[*]}" | sed 's|/| / |g'
}
row() { # label, name, report infix ("" or _left_right), maps (refined or raw)
  local prefix="" f_flips="–" t_flips="–"
  if [ "$4" = raw ]; then prefix=raw_; else f_flips=$(both "$2" "$3_eval" flips); t_flips=$(both "$2" "$3_tosca_eval" flips); fi
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$1" "$(both "$2" "$3_eval" "${prefix}mean_error_x100")" \
    "$(both "$2" "$3_eval" "${prefix}median_error_x100")" "$f_flips" "$(both "$2" "$3_tosca_eval" "${prefix}mean_error_x100")" \
    "$t_flips" "$(both "$2" "" validation)"
}
summary="$work/ablations.md"
{
  echo "Ablations: configs/ablation.json, 3000 steps each from scratch, seeds 1 / 2; $pairs of the 380 FAUST_r test"
  echo "pairs and $pairs of the 554 TOSCA human pairs, evenly spaced; $(date -u '+%Y-%m-%d'). Geodesic error x100;"
  echo "validation: the run's own (subject 7 onto the template, plain nearest neighbours)."
  echo
  echo "| run | FAUST_r mean | FAUST_r median | FAUST_r flips | TOSCA humans mean | TOSCA flips | validation |"
  echo "|---|---|---|---|---|---|---|"
  row "full method (refined maps)" full "" refined
  row "full method, raw maps (without refinement)" full "" raw
  row "full method with the left-right decision" full _left_right refined
  for v in "${variants[@]:1}"; do
    IFS='|' read -r name label _ <<< "$v"
    row "$label" "$name" "" refined
    row "$label, raw maps" "$name" "" raw
  done
} > "$summary"
cat "$summary"
