// Shared checks of the vehicle-shift tests.
#ifndef AMTCAL_TESTS_VEHICLE_TEST_SUPPORT_HPP
#define AMTCAL_TESTS_VEHICLE_TEST_SUPPORT_HPP

#include <algorithm>
#include <vector>

namespace amtcal::calib::testing {

/// The plant's synchronizer stages after the trigger (repeats merged) contain the old gear's
/// disengagement first (5, 4, ..., 0 free in neutral). From the last 0 on, the engagement must
/// show the five stages of thesis §2.1.2 first appearing in order 1..5, end engaged, and never go
/// back once unlocked (stage 3); lifting off the ring and locking again inside 1-2 is allowed.
/// The stages after the last time the sleeve was free in neutral (empty if it never was).
inline std::vector<int> engagement_stages(const std::vector<int>& stages) {
  const auto last_free = std::find(stages.rbegin(), stages.rend(), 0);
  if (last_free == stages.rend()) return {};
  return std::vector<int>(last_free.base(), stages.end());
}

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

/// How often the sleeve locks on the ring (enters stage 2 from stage 1) in the engagement, i.e.
/// from the last time it was free in neutral on. 1 for a clean shift; more means it lifted off
/// the ring during the synchronization and hit it again.
inline int ring_locks_in_engagement(const std::vector<int>& stages) {
  const std::vector<int> engagement = engagement_stages(stages);
  int locks = 0;
  for (std::size_t i = 1; i < engagement.size(); ++i) {
    if (engagement[i] == 2 && engagement[i - 1] == 1) ++locks;
  }
  return locks;
}

}  // namespace amtcal::calib::testing

#endif  // AMTCAL_TESTS_VEHICLE_TEST_SUPPORT_HPP
