#!/usr/bin/env bash
# clang-tidy over every tcu/ source with tcu/.clang-tidy, using the compile commands of a
# configured host build (default: build/). Exits non-zero on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "run-clang-tidy: $build_dir/compile_commands.json missing; configure first (cmake --preset default)" >&2
  exit 2
fi
mapfile -t sources < <(find tcu/src -name '*.cpp' | sort)
echo "run-clang-tidy: ${#sources[@]} tcu sources"
clang-tidy -p "$build_dir" --quiet --extra-arg=-Wno-unknown-warning-option "${sources[@]}"
echo "run-clang-tidy: clean"
