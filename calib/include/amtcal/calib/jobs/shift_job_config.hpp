// The shift problem's part of a job file, shared by `optimize` and `compare`: where the
// synchronizer shift starts ([operating_point], the SyncBenchSetup fields) and how the TCU
// drives it ([controller]: position controller, sensor noise, tail). Schema: docs/MOO.md.
#ifndef AMTCAL_CALIB_JOBS_SHIFT_JOB_CONFIG_HPP
#define AMTCAL_CALIB_JOBS_SHIFT_JOB_CONFIG_HPP

#include <string>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"

namespace amtcal::calib::jobs {

struct ShiftJobConfig {
  SyncBenchSetup setup;
  /// Its durations are the optimizer's decision variables. run.calibration is set when the
  /// config names a calibration file; otherwise the TCU's compiled-in default calibration
  /// (the GA-tuned one, docs/TUNING.md) with `type`'s controller flags is used.
  SyncShiftRun run;
  std::string calibration_file;  ///< as resolved (relative to the config file's directory); empty = default
};

/// Reads the optional [operating_point] and [controller] tables of the config's root
/// (defaults: the thesis's 1->2 shift at 1660 1/min with ASMC, SyncBenchSetup / SyncShiftRun
/// defaults). [controller] calibration = "FILE" loads an actuator calibration file
/// (calib/formats/actuator_calibration_csv.hpp; a relative path is taken from the config file's
/// directory): used as it is, or with `type`'s controller flags if `type` is given too.
/// InputError (file:line:column: field: reason) on bad input, the calibration file's own
/// errors naming that file.
ShiftJobConfig read_shift_job_config(ConfigFile& config);

/// A one-line canonical description (every field, exact values; a calibration by the 64-bit
/// FNV-1a hash of its canonical file text), for checkpoint matching.
std::string describe(const ShiftJobConfig& c);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_SHIFT_JOB_CONFIG_HPP
