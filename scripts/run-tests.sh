#!/usr/bin/env bash
# The whole test suite: installs the dependencies, builds with warnings as errors, runs every
# test that CI runs (labels unit and validation), then builds again under AddressSanitizer and
# UndefinedBehaviorSanitizer and runs the unit tests once more. The sanitizer build makes only what
# those tests need (target hoverlab_unit_tests: the unit test binaries and the hoverlab executable)
# with -g1 rather than Debug's -g: line tables and inlined frames, so the sanitizers' stack traces
# keep every file:line, without the local-variable info that made each compile ~40 % slower.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)
phase() { echo "== $* (at ${SECONDS} s)"; }

phase "build (release)"
./scripts/build.sh
phase "tests: unit and validation"
ctest --test-dir build --output-on-failure -j "$jobs" -L 'unit|validation'

phase "build (AddressSanitizer + UndefinedBehaviorSanitizer): what the unit tests need"
BUILD_DIR=build-asan BUILD_TARGETS=hoverlab_unit_tests ./scripts/build.sh -DHOVERLAB_SANITIZE=ON -DHOVERLAB_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1
phase "tests under sanitizers: unit"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/.ci/lsan.supp":print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit
echo "all tests passed (${SECONDS} s)"
