#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs the main job: dense correspondence
# between the two shipped example humans with the shipped default model. Writes the map
# (one target vertex per source vertex), both shapes coloured through it (PLY), and a
# headless sgsoft_view screenshot, all under build/main-job/.
#   scripts/setup-and-run.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
out=build/main-job
mkdir -p "$out"
a=examples/data/human_a.off
b=examples/data/human_b.off
build/apps/sgsoft_match "$a" "$b" --map "$out/human_a__human_b.map" --scores "$out/human_a__human_b.scores" \
    --colors "$out/colours" --gt examples/data/human_a.vts examples/data/human_b.vts
build/apps/sgsoft_view "$a" "$b" --map "$out/human_a__human_b.map" \
    --gt examples/data/human_a.vts examples/data/human_b.vts --screenshot "$out/human_a__human_b.png"
echo "main job done: $out/human_a__human_b.map, $out/human_a__human_b.png"
