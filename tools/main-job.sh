#!/usr/bin/env bash
# The main job (README "Quick start"): installs missing Debian packages, builds the default
# preset and runs the default calibration campaign end to end:
#   1. the thesis's 1->2 synchronizer shift in SiL (real TCU actuator control against the CVODE
#      plant, middle pick 92/182/84 ms), trace written, and evaluated again standalone;
#   2. the default campaign (configs/campaign_default.toml): 1->2 and 2->3 power upshifts at
#      1500 and 2500 1/min, MLIA (GP-HM) per operating point, comfort/middle/sport picks ->
#      trajectory maps (CSV), DCM export, Pareto fronts, summary;
#   3. plots: each front with its picks (Fig. 5.16), the SiL trace (Fig. 5.17), each map as a
#      heat map;
#   4. the maps checked by the TCU's table generator, ready for -DAMTCAL_TCU_MAPS=...
# Re-running resumes: finished operating points are kept in out/main-job/campaign/state.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
out=out/main-job
camp=$out/campaign
mkdir -p "$out" "$out/plots"
echo "== 1. SiL: thesis 1->2 synchronizer shift, evaluated standalone =="
build/bin/amtcal-sil --signals all --out "$out/sil_1_2_middle.csv"
build/bin/amtcal-calib evaluate "$out/sil_1_2_middle.csv"
echo "== 2. campaign: configs/campaign_default.toml =="
start=$(date +%s)
status=0
build/bin/amtcal-calib campaign --config configs/campaign_default.toml --out "$camp" || status=$?
echo "campaign: $(( $(date +%s) - start )) s wall time"
echo "== 3. plots =="
# Debian's matplotlib belongs to /usr/bin/python3 (another python3 may come first on PATH).
py=""
for p in python3 /usr/bin/python3; do
  if command -v "$p" >/dev/null && "$p" -c "import matplotlib" 2>/dev/null; then py=$p; break; fi
done
if [ -n "$py" ]; then
  for f in "$camp"/fronts/*.csv; do
    "$py" tools/plots/plot_front.py "$f" --out "$out/plots/front_$(basename "$f" .csv).png"
  done
  for m in "$camp"/maps/*.csv; do
    "$py" tools/plots/plot_map.py "$m" --out "$out/plots/map_$(basename "$m" .csv).png"
  done
  "$py" tools/plots/plot_trace.py "$out/sil_1_2_middle.csv" --out "$out/plots/trace_sil_1_2_middle.png"
else
  echo "plots skipped: no python3 with matplotlib (Debian package python3-matplotlib)"
fi
echo "== 4. maps checked by the TCU table generator =="
maps=$(ls "$camp"/maps/*.csv | tr '\n' ';')
python3 cmake/generators/amtcal_mapgen.py --check "$camp"/maps/*.csv && echo "mapgen: maps valid"
cat <<MSG

main-job: results in $out/
  $camp/maps/*.csv        trajectory maps (docs/MAP_FORMAT.md), $camp/maps.dcm (INCA/CANape)
  $camp/fronts/*.csv      Pareto front per operating point, picks marked
  $camp/summary.txt       picks, evaluations, wall time
  $out/plots/*.png        fronts (Fig. 5.16), maps (heat maps), SiL trace (Fig. 5.17)
  $out/sil_1_2_middle.csv SiL trace of the thesis shift
Build a TCU with these maps, from the project root (docs/CALIBRATION.md):
  cmake --preset cortex-m7 -DAMTCAL_TCU_MAPS="${maps%;}" && cmake --build --preset cortex-m7
MSG
exit $status
