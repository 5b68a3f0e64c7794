// Position-tracking comparison of the synchronizer controllers, like thesis Tables 3.6 / 3.7
// (ASMC, ASMC without fuzzy tuner, ASMC without SMPC, PI) on the default shift and on the
// adaptability sweeps of Fig. 3.26 / 3.27. e_max, e_RMS, e_NRMS (eq. 3.20) of the true sleeve
// position against the TCU's reference over the whole recorded run (trigger to the end of the
// trajectory + tail), normalized by the reference's range (10 mm): a fixed window, so a shift
// that stalls (sleeve blocked, never engaged) still gets its — large — tracking error instead
// of no number at all. Whether the shift completed is reported beside it.
#ifndef AMTCAL_CALIB_TRACKING_COMPARISON_HPP
#define AMTCAL_CALIB_TRACKING_COMPARISON_HPP

#include <string>
#include <vector>

#include "amtcal/calib/sil/sync_shift.hpp"

namespace amtcal::calib {

struct TrackingCase {
  std::string name;  ///< e.g. "default", "t3 sweep 80 ms"
  SyncShiftRun run;  ///< controller is replaced per row
};

struct TrackingRow {
  SyncController controller = SyncController::Asmc;
  std::string case_name;
  double t1_ms = 0.0, t2_ms = 0.0, t3_ms = 0.0;
  bool completed = false;
  std::string failure;  ///< why the shift did not complete (empty when it did)
  double e_max_mm = 0.0, e_rms_mm = 0.0, e_nrms_pct = 0.0;
  double effort_A_s = 0.0;  ///< valve effort: SyncShiftResult::current_target_variation_A_s
};

/// Fig. 3.26: t3 from 80 to 233 ms with t1 200, t2 100; Fig. 3.27: t2 from 80 to 233 ms with
/// t1 100, t3 100 (five values each, evenly spaced). `base` supplies noise, seed and tail.
std::vector<TrackingCase> adaptability_sweeps(const SyncShiftRun& base);

/// Every controller on every case (controller-major order).
/// base: the calibration each controller's flags are applied to (default: the TCU's default).
std::vector<TrackingRow> compare_controllers(SyncShiftBench& bench, const std::vector<TrackingCase>& cases,
                                             const std::vector<SyncController>& controllers,
                                             const tcu::ActuatorCalibration* base = nullptr);

/// e_max, e_RMS, e_NRMS over every sample of a trace (needs gear_position_ref_mm).
void fixed_window_tracking(const ShiftTrace& trace, TrackingRow& row);

/// Mean e_NRMS of one controller's rows.
double mean_e_nrms_pct(const std::vector<TrackingRow>& rows, SyncController c);

/// A readable table.
std::string tracking_table(const std::vector<TrackingRow>& rows);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TRACKING_COMPARISON_HPP
