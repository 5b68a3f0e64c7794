#!/usr/bin/env bash
# The whole test suite: installs missing Debian packages, builds the default preset and
# runs every ctest (labels tcu, rules, plant, calib, sil, bus, cli). Extra arguments go to ctest,
# e.g. tools/run-tests.sh -L plant.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset default
cmake --build --preset default
ctest --preset default "$@"
