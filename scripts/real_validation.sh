#!/usr/bin/env bash
# Validation of a zero-shot model on real human scans it never trains on, and never on test
# shapes: every fourth FAUST_r TRAINING shape (tr_reg_000, 004, ..., 076: subjects 0-7, 20
# shapes, 380 ordered pairs), as published and re-triangulated with a density gradient
# (graded remeshing, area ratio 5, like FAUST_a's 3.1-5.5). The synthetic validation set
# does not show whole-body left-right flips; these sets do, so a model's handedness is
# checked here. The zero-shot model never trains on these shapes (the human model does: do
# not validate it here). Sets and reports go to OUTDIR.
#   scripts/real_validation.sh [BUILD_DIR] [DATA_DIR] [MODEL] [OUTDIR]
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
model=${3:-models/zero_shot.sgsoft}
out=${4:-$build/real_validation}
faust=$(realpath "$data/FAUST_r/vtx_5k")
published=$out/faust_r_train_every4
graded=$out/faust_r_train_every4_graded
mkdir -p "$published/shapes" "$published/corres" "$graded/shapes" "$graded/corres"
for i in $(seq 0 4 79); do
  name=$(printf "tr_reg_%03d" "$i")
  ln -sf "$faust/$name.off" "$published/shapes/$name.off"
  for gt in "$name.vts" "$name.sym.vts"; do ln -sf "$faust/corres/$gt" "$published/corres/$gt"; done
  if [ ! -f "$graded/shapes/$name.off" ]; then
    # Edge 0.016 sqrt(area) keeps about 5k vertices; the seed picks the gradient's direction.
    "$build/bench/triangulation_probe" remesh "$faust/$name.off" "$faust/corres/$name.vts" "$graded/tmp" \
      graded 0.016 5 $((i + 1)) > /dev/null
    # The same remeshing again carries the mirrored ground truth (for the flip rate).
    "$build/bench/triangulation_probe" remesh "$faust/$name.off" "$faust/corres/$name.sym.vts" "$graded/sym" \
      graded 0.016 5 $((i + 1)) > /dev/null
    cmp -s "$graded/tmp.off" "$graded/sym.off" || { echo "graded remeshing of $name is not repeatable" >&2; exit 1; }
    mv "$graded/tmp.off" "$graded/shapes/$name.off"
    mv "$graded/tmp.vts" "$graded/corres/$name.vts"
    mv "$graded/sym.vts" "$graded/corres/$name.sym.vts"
    rm "$graded/sym.off"
  fi
done
tag=$(basename "$model" .sgsoft)
eval=("$build/apps/sgsoft_eval" --method sgsoft --model "$model" --split train --cache "$out/cache" --quiet)
"${eval[@]}" --dataset "$published" --report "$out/${tag}_published.json"
"${eval[@]}" --dataset "$graded" --report "$out/${tag}_graded.json"
cat "$out/${tag}_published.md" "$out/${tag}_graded.md"
