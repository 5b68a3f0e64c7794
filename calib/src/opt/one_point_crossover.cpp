#include "amtcal/calib/opt/one_point_crossover.hpp"

namespace amtcal::calib::opt {

Vector one_point_crossover(const Vector& head, const Vector& tail, Random& rng) {
  Vector child = head;
  if (head.size() < 2) return child;
  const std::size_t cut = 1 + static_cast<std::size_t>(rng.below(head.size() - 1));  // 1..n-1
  for (std::size_t j = cut; j < head.size(); ++j) child[j] = tail[j];
  return child;
}

}  // namespace amtcal::calib::opt
