#!/usr/bin/env bash
# The main job: installs missing Debian packages, builds the default preset and runs the
# most complete end-to-end job amtcal has (see README.md, "Quick start").
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
build/bin/amtcal-calib --version
echo "main-job: cost of one TCU step on this host:"
build/bin/amtcal-bench --benchmark_filter=BM_TcuStep --benchmark_min_time=0.2
