// Shared checks of the vehicle-shift tests.
#ifndef AMTCAL_TESTS_VEHICLE_TEST_SUPPORT_HPP
#define AMTCAL_TESTS_VEHICLE_TEST_SUPPORT_HPP

#include <algorithm>
#include <vector>

#include "amtcal/calib/sil/ring_locks.hpp"

namespace amtcal::calib::testing {

/// The plant's synchronizer stages after the trigger (repeats merged) contain the old gear's
/// disengagement first (5, 4, ..., 0 free in neutral). From the last 0 on, the engagement must
/// show the five stages of thesis §2.1.2 first appearing in order 1..5, end engaged, and never go
/// back once unlocked (stage 3); lifting off the ring and locking again inside 1-2 is allowed.
inline bool engagement_stages_in_order(const std::vector<int>& stages) {
  const std::vector<int> engagement = engagement_stages(stages);
  if (engagement.empty()) return false;
  std::vector<int> first;
  for (int s : engagement) {
    if (std::find(first.begin(), first.end(), s) == first.end()) first.push_back(s);
  }
  if (first != std::vector<int>{1, 2, 3, 4, 5}) return false;
  const auto unlocked = std::find(engagement.begin(), engagement.end(), 3);
  return std::is_sorted(unlocked, engagement.end()) && engagement.back() == 5;
}

}  // namespace amtcal::calib::testing

#endif  // AMTCAL_TESTS_VEHICLE_TEST_SUPPORT_HPP
