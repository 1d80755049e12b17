#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang).
#   scripts/sanitize-test.sh [BUILD_DIR]     (default build-asan/, shared with scripts/fuzz.sh)
# Undefined behaviour aborts the test that triggers it; leaks are reported except those
# inside the uninstrumented third-party libraries listed in test/sanitizer/lsan.supp.
# Takes about an hour on 2 cores (build included); CI runs the plain suite instead.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}
scripts/install-deps.sh
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=-gline-tables-only \
    -DSGSOFT_SANITIZE=ON -DSGSOFT_BUILD_FUZZERS=ON -DSGSOFT_BUILD_BENCHMARKS=OFF -DSGSOFT_BUILD_EXAMPLES=OFF
fi
cmake "$build" > /dev/null
cmake --build "$build" -j2
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/test/sanitizer/lsan.supp:print_suppressions=0
cd "$build"
ctest --output-on-failure --timeout 3000 -j1
