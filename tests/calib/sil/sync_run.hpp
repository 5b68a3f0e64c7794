// A synchronizer-shift run with the given trajectory durations (the SiL tests' shorthand).
#ifndef AMTCAL_TESTS_SYNC_RUN_HPP
#define AMTCAL_TESTS_SYNC_RUN_HPP

#include <vector>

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

/// Thesis Table 6.3's five trajectories in order of rising tsyn: reference, sport, middle, random,
/// comfort (t1, t2, t3 in ms).
inline const std::vector<std::vector<double>>& table_6_3_trajectories() {
  static const std::vector<std::vector<double>> t{
      {40, 45, 48}, {76, 84, 82}, {92, 182, 84}, {226, 155, 209}, {216, 242, 227}};
  return t;
}

}  // namespace amtcal::calib::testing

#endif  // AMTCAL_TESTS_SYNC_RUN_HPP
