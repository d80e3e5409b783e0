#!/usr/bin/env bash
# Configures and builds hoverlab into BUILD_DIR (default build/). Extra arguments go to CMake.
# BUILD_TARGETS (space-separated) builds only those targets, e.g. BUILD_TARGETS=hoverlab_unit_tests
# for the unit test binaries and the hoverlab executable they run; default: everything.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
else
  cmake -S . -B "$build_dir" "$@" >/dev/null
fi
targets=()
if [ -n "${BUILD_TARGETS:-}" ]; then
  read -r -a names <<<"$BUILD_TARGETS"
  targets=(--target "${names[@]}")
fi
cmake --build "$build_dir" --parallel "$(nproc)" "${targets[@]}"
