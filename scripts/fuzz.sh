#!/usr/bin/env bash
# Runs every libFuzzer target (fuzz/) for SECONDS each, two at a time on a 2-core machine.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      (default: 600 s, all nine targets)
# Builds the clang ASan + UBSan tree build-asan/ if needed (SGSOFT_FUZZ_BUILD overrides), seeds
# each corpus with small valid files (make_fuzz_seeds), the shipped example shapes and the saved
# regression inputs (test/data/fuzz/), and prints executions, corpus size and findings per
# target. A crash, leak or hang leaves its input in build-asan/fuzz-runs/artifacts/TARGET/:
# copy it to test/data/fuzz/TARGET/ once fixed, and test_fuzz_regressions replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(off obj ply pcd integer_files model json_config binary_caches descriptor_file)
fi
build=${SGSOFT_FUZZ_BUILD:-build-asan}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=-gline-tables-only \
    -DSGSOFT_SANITIZE=ON -DSGSOFT_BUILD_FUZZERS=ON -DSGSOFT_BUILD_BENCHMARKS=OFF -DSGSOFT_BUILD_EXAMPLES=OFF
fi
cmake "$build" > /dev/null # picks up new targets before they are named below
cmake --build "$build" -j2 --target make_fuzz_seeds $(printf 'fuzz_%s ' "${targets[@]}")

work=$build/fuzz-runs
rm -rf "$work/seeds"
"$build/fuzz/make_fuzz_seeds" "$work/seeds" configs
cp examples/data/human_a.off "$work/seeds/off/"
cp examples/data/human_a.vts "$work/seeds/integer_files/"
cp examples/data/human_a.json "$work/seeds/json_config/"

run_target() {
  local t=$1
  mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
  # Exit status 0: no finding in the time given; anything else is reported below.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
    "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=3072 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" \
      "$work/corpus/$t" "$work/seeds/$t" "test/data/fuzz/$t" > "$work/$t.log" 2>&1 || true
}
export -f run_target
export build work seconds
printf '%s\n' "${targets[@]}" | xargs -P "${SGSOFT_FUZZ_JOBS:-$(nproc)}" -I{} bash -c 'run_target {}'

printf '%-14s %12s %10s %8s\n' target executions corpus findings
status=0
for t in "${targets[@]}"; do
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/$t.log" | awk '{print $2}' | tail -1)
  corpus=$(find "$work/corpus/$t" -type f | wc -l)
  findings=$(find "$work/artifacts/$t" -type f | wc -l)
  printf '%-14s %12s %10s %8s\n' "$t" "${execs:-?}" "$corpus" "$findings"
  if [ "$findings" -ne 0 ] || [ -z "$execs" ]; then status=1; fi
done
exit $status
