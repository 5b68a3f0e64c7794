// The shift problem's part of a job file, shared by `optimize` and `compare`: where the
// synchronizer shift starts ([operating_point], the SyncBenchSetup fields) and how the TCU
// drives it ([controller]: position controller, sensor noise, tail). Schema: docs/MOO.md.
#ifndef AMTCAL_CALIB_JOBS_SHIFT_JOB_CONFIG_HPP
#define AMTCAL_CALIB_JOBS_SHIFT_JOB_CONFIG_HPP

#include <string>

#include "amtcal/calib/config.hpp"
#include "amtcal/calib/sync_shift.hpp"

namespace amtcal::calib::jobs {

struct ShiftJobConfig {
  SyncBenchSetup setup;
  SyncShiftRun run;  ///< its durations are the optimizer's decision variables
};

/// Reads the optional [operating_point] and [controller] tables of root (defaults: the
/// thesis's 1->2 shift at 1660 1/min with ASMC, SyncBenchSetup / SyncShiftRun defaults);
/// InputError (file:line:column: field: reason) on bad input.
ShiftJobConfig read_shift_job_config(ConfigTable& root);

/// A one-line canonical description (every field, exact values), for checkpoint matching.
std::string describe(const ShiftJobConfig& c);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_SHIFT_JOB_CONFIG_HPP
