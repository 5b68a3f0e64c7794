#!/usr/bin/env bash
# The main job: installs missing Debian packages, builds the default preset and runs the most
# complete end-to-end job amtcal has today (README "Quick start"):
#   1. the thesis's 1->2 synchronizer shift in SiL (real TCU actuator control against the
#      CVODE plant, middle pick t = 92/182/84 ms), trace written to out/main-job/;
#   2. the same trace evaluated again by the standalone evaluator (as a measured log would be);
#   3. the five multi-objective algorithms compared on ZDT1 and DTLZ2 (thesis §5.2).
# It grows into the default calibration campaign as the calibration issues land.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
out=out/main-job
mkdir -p "$out"
echo "== 1. SiL: thesis 1->2 synchronizer shift =="
build/bin/amtcal-sil --signals all --out "$out/sil_1_2_middle.csv"
echo "== 2. evaluate the trace standalone =="
build/bin/amtcal-calib evaluate "$out/sil_1_2_middle.csv"
echo "== 3. algorithm comparison on benchmark problems =="
build/bin/amtcal-calib compare --config configs/compare_benchmarks.toml --out "$out/compare" | tail -n 30
echo "main-job: results in $out/ (sil_1_2_middle.csv, compare/compare.csv, compare/summary.txt)"
