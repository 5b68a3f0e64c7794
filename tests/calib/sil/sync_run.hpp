// A synchronizer-shift run with the given trajectory durations (the SiL tests' shorthand).
#ifndef AMTCAL_TESTS_SYNC_RUN_HPP
#define AMTCAL_TESTS_SYNC_RUN_HPP

#include "amtcal/calib/sil/sync_shift.hpp"

namespace amtcal::calib::testing {

inline SyncShiftRun run_with(double t1_ms, double t2_ms, double t3_ms, SyncController c = SyncController::Asmc) {
  SyncShiftRun r;
  r.t1_ms = t1_ms;
  r.t2_ms = t2_ms;
  r.t3_ms = t3_ms;
  r.controller = c;
  return r;
}

}  // namespace amtcal::calib::testing

#endif  // AMTCAL_TESTS_SYNC_RUN_HPP
