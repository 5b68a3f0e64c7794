#include "amtcal/calib/opt/proportional_cloning.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/calib/opt/crowding_distance.hpp"

namespace amtcal::calib::opt {

std::vector<std::size_t> clone_counts(const Vector& finite_crowding, std::size_t nc) {
  double sum = 0.0;
  for (double v : finite_crowding) sum += v;
  std::vector<std::size_t> q(finite_crowding.size(), 1);
  if (!(sum > 0.0)) return q;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double share = static_cast<double>(nc) * finite_crowding[i] / sum;  // eq. 5.8
    q[i] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(share - 1e-9)));
  }
  return q;
}

std::vector<Individual> proportional_clones(const std::vector<Individual>& active, std::size_t nc,
                                            std::vector<std::size_t>* parent) {
  const std::vector<std::size_t> q = clone_counts(finite_crowding_distance(objectives_of(active)), nc);
  std::vector<Individual> clones;
  if (parent != nullptr) parent->clear();
  for (std::size_t i = 0; i < active.size(); ++i) {
    for (std::size_t j = 0; j < q[i]; ++j) {
      clones.push_back(active[i]);
      if (parent != nullptr) parent->push_back(i);
    }
  }
  return clones;
}

}  // namespace amtcal::calib::opt
