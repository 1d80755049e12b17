#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs the test suite.
#   scripts/setup-and-test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j2
ctest --test-dir "$build" -j2 --output-on-failure --timeout 900
