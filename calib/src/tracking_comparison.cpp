#include "amtcal/calib/tracking_comparison.hpp"

#include <fmt/core.h>

namespace amtcal::calib {

std::vector<TrackingCase> adaptability_sweeps(const SyncShiftRun& base) {
  std::vector<TrackingCase> cases;
  constexpr double kFirst_ms = 80.0, kLast_ms = 233.0;
  constexpr int kPoints = 5;
  for (int i = 0; i < kPoints; ++i) {
    const double v = kFirst_ms + (kLast_ms - kFirst_ms) * i / (kPoints - 1);
    SyncShiftRun r = base;
    r.t1_ms = 200.0;
    r.t2_ms = 100.0;
    r.t3_ms = v;
    cases.push_back({fmt::format("t3 sweep {:g} ms", v), r});
  }
  for (int i = 0; i < kPoints; ++i) {
    const double v = kFirst_ms + (kLast_ms - kFirst_ms) * i / (kPoints - 1);
    SyncShiftRun r = base;
    r.t1_ms = 100.0;
    r.t2_ms = v;
    r.t3_ms = 100.0;
    cases.push_back({fmt::format("t2 sweep {:g} ms", v), r});
  }
  return cases;
}

std::vector<TrackingRow> compare_controllers(SyncShiftBench& bench, const std::vector<TrackingCase>& cases,
                                             const std::vector<SyncController>& controllers) {
  std::vector<TrackingRow> rows;
  for (SyncController c : controllers) {
    for (const TrackingCase& tc : cases) {
      SyncShiftRun run = tc.run;
      run.controller = c;
      const SyncShiftResult r = bench.run(run);
      TrackingRow row;
      row.controller = c;
      row.case_name = tc.name;
      row.t1_ms = run.t1_ms;
      row.t2_ms = run.t2_ms;
      row.t3_ms = run.t3_ms;
      row.failure = r.failure(bench.setup().to_gear);
      row.ok = row.failure.empty() && r.criteria.e_nrms_pct.has_value();
      if (row.ok) {
        row.e_max_mm = *r.criteria.e_max_mm;
        row.e_rms_mm = *r.criteria.e_rms_mm;
        row.e_nrms_pct = *r.criteria.e_nrms_pct;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

std::string tracking_table(const std::vector<TrackingRow>& rows) {
  std::string s = fmt::format("{:<14} {:<18} {:>15} {:>9} {:>9} {:>10}\n", "controller", "case", "t1/t2/t3 ms",
                              "e_max mm", "e_RMS mm", "e_NRMS %");
  for (const TrackingRow& r : rows) {
    const std::string t = fmt::format("{:g}/{:g}/{:g}", r.t1_ms, r.t2_ms, r.t3_ms);
    if (r.ok) {
      s += fmt::format("{:<14} {:<18} {:>15} {:>9.3f} {:>9.3f} {:>10.2f}\n", controller_name(r.controller), r.case_name,
                       t, r.e_max_mm, r.e_rms_mm, r.e_nrms_pct);
    } else {
      s += fmt::format("{:<14} {:<18} {:>15} {}\n", controller_name(r.controller), r.case_name, t, r.failure);
    }
  }
  return s;
}

}  // namespace amtcal::calib
