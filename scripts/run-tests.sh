#!/usr/bin/env bash
# The whole test suite: installs the dependencies, builds with warnings as errors, runs every
# test that CI runs (labels unit and validation), then builds again under AddressSanitizer and
# UndefinedBehaviorSanitizer and runs the unit tests once more.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)

echo "== build (release)"
./scripts/build.sh
echo "== tests: unit and validation"
ctest --test-dir build --output-on-failure -j "$jobs" -L 'unit|validation'

echo "== build (AddressSanitizer + UndefinedBehaviorSanitizer)"
BUILD_DIR=build-asan ./scripts/build.sh -DHOVERLAB_SANITIZE=ON -DHOVERLAB_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=Debug
echo "== tests under sanitizers: unit"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/.ci/lsan.supp":print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit
echo "all tests passed"
