#include "amtcal/calib/opt/coverage_metric.hpp"

#include "amtcal/calib/opt/individual.hpp"

namespace amtcal::calib::opt {

double coverage(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  if (b.empty()) return 1.0;
  std::size_t covered = 0;
  for (const Vector& fb : b) {
    for (const Vector& fa : a) {
      if (weakly_dominates(fa, fb)) {
        ++covered;
        break;
      }
    }
  }
  return static_cast<double>(covered) / static_cast<double>(b.size());  // eq. 5.16
}

}  // namespace amtcal::calib::opt
