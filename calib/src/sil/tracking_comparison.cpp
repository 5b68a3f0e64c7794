#include "amtcal/calib/sil/tracking_comparison.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace amtcal::calib {

std::vector<TrackingCase> adaptability_sweeps(const SyncShiftRun& base) {
  std::vector<TrackingCase> cases;
  constexpr double kFirst_ms = 80.0, kLast_ms = 233.0;
  constexpr int kPoints = 5;
  for (int i = 0; i < kPoints; ++i) {
    const double v = std::round(kFirst_ms + (kLast_ms - kFirst_ms) * i / (kPoints - 1));
    SyncShiftRun r = base;
    r.t1_ms = 200.0;
    r.t2_ms = 100.0;
    r.t3_ms = v;
    cases.push_back({fmt::format("t3 sweep {:g} ms", v), r});
  }
  for (int i = 0; i < kPoints; ++i) {
    const double v = std::round(kFirst_ms + (kLast_ms - kFirst_ms) * i / (kPoints - 1));
    SyncShiftRun r = base;
    r.t1_ms = 100.0;
    r.t2_ms = v;
    r.t3_ms = 100.0;
    cases.push_back({fmt::format("t2 sweep {:g} ms", v), r});
  }
  return cases;
}

void fixed_window_tracking(const ShiftTrace& trace, TrackingRow& row) {
  const std::vector<double>& ref = trace.gear_position_ref_mm;
  if (ref.empty() || ref.size() != trace.gear_position_mm.size()) {
    throw std::invalid_argument("tracking needs the position reference column");
  }
  double sq = 0.0, e_max = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double e = ref[i] - trace.gear_position_mm[i];
    sq += e * e;
    e_max = std::max(e_max, std::abs(e));
  }
  const auto [lo, hi] = std::minmax_element(ref.begin(), ref.end());
  row.e_max_mm = e_max;
  row.e_rms_mm = std::sqrt(sq / static_cast<double>(ref.size()));
  row.e_nrms_pct = (*hi > *lo) ? 100.0 * row.e_rms_mm / (*hi - *lo) : 0.0;  // eq. 3.20
}

double mean_e_nrms_pct(const std::vector<TrackingRow>& rows, SyncController c) {
  double sum = 0.0;
  int n = 0;
  for (const TrackingRow& r : rows) {
    if (r.controller != c) continue;
    sum += r.e_nrms_pct;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

std::vector<TrackingRow> compare_controllers(SyncShiftBench& bench, const std::vector<TrackingCase>& cases,
                                             const std::vector<SyncController>& controllers,
                                             const tcu::ActuatorCalibration* base) {
  std::vector<TrackingRow> rows;
  TraceRecorder recorder;
  for (SyncController c : controllers) {
    for (const TrackingCase& tc : cases) {
      SyncShiftRun run = tc.run;
      run.controller = c;
      run.stop_once_evaluated = false;  // the fixed window is the whole trajectory and tail
      if (base != nullptr) run.calibration = actuator_calibration_for(c, *base);
      const SyncShiftResult r = bench.run(run, recorder);
      TrackingRow row;
      row.controller = c;
      row.case_name = tc.name;
      row.t1_ms = run.t1_ms;
      row.t2_ms = run.t2_ms;
      row.t3_ms = run.t3_ms;
      row.failure = r.failure(bench.setup().to_gear);
      row.completed = row.failure.empty();
      row.effort_A_s = r.current_target_variation_A_s();
      if (recorder.shift_trace().size() > 0) fixed_window_tracking(recorder.shift_trace(), row);
      rows.push_back(row);
    }
  }
  return rows;
}

std::string tracking_table(const std::vector<TrackingRow>& rows) {
  std::string s = fmt::format("{:<14} {:<16} {:>12} {:>9} {:>9} {:>9} {:>10}  {}\n", "controller", "case",
                              "t1/t2/t3 ms", "e_max mm", "e_RMS mm", "e_NRMS %", "effort A/s", "shift");
  for (const TrackingRow& r : rows) {
    s += fmt::format("{:<14} {:<16} {:>12} {:>9.3f} {:>9.3f} {:>9.2f} {:>10.1f}  {}\n", controller_name(r.controller),
                     r.case_name, fmt::format("{:g}/{:g}/{:g}", r.t1_ms, r.t2_ms, r.t3_ms), r.e_max_mm, r.e_rms_mm,
                     r.e_nrms_pct, r.effort_A_s, r.completed ? "completed" : r.failure);
  }
  std::vector<SyncController> seen;
  for (const TrackingRow& r : rows) {
    if (std::find(seen.begin(), seen.end(), r.controller) == seen.end()) seen.push_back(r.controller);
  }
  for (SyncController c : seen) {
    int done = 0, n = 0;
    for (const TrackingRow& r : rows) {
      if (r.controller != c) continue;
      ++n;
      done += r.completed ? 1 : 0;
    }
    s += fmt::format("{:<14} mean e_NRMS {:.2f} %, {} of {} shifts completed\n", controller_name(c),
                     mean_e_nrms_pct(rows, c), done, n);
  }
  return s;
}

}  // namespace amtcal::calib
