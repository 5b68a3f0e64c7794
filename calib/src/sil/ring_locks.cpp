#include "amtcal/calib/sil/ring_locks.hpp"

#include <algorithm>

namespace amtcal::calib {

std::vector<int> engagement_stages(const std::vector<int>& stages) {
  const auto last_free = std::find(stages.rbegin(), stages.rend(), 0);
  if (last_free == stages.rend()) return {};
  return std::vector<int>(last_free.base(), stages.end());
}

int ring_locks_in_engagement(const std::vector<int>& stages) {
  const std::vector<int> engagement = engagement_stages(stages);
  int locks = 0;
  for (std::size_t i = 1; i < engagement.size(); ++i) {
    if (engagement[i] == 2 && engagement[i - 1] == 1) ++locks;
  }
  return locks;
}

}  // namespace amtcal::calib
