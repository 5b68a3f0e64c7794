#include "amtcal/calib/opt/immune_selection.hpp"

#include "amtcal/calib/opt/crowding_distance.hpp"
#include "amtcal/calib/opt/pareto_archive.hpp"

namespace amtcal::calib::opt {

namespace {
std::vector<Individual> least_crowded_members(const std::vector<Individual>& set, std::size_t n) {
  if (set.size() <= n) return set;
  std::vector<Individual> out;
  for (std::size_t i : least_crowded(crowding_distance(objectives_of(set)), n)) out.push_back(set[i]);
  return out;
}
}  // namespace

std::vector<Individual> update_dominant(const std::vector<Individual>& b, std::size_t n_dominant) {
  return least_crowded_members(pareto_filter(b), n_dominant);
}

std::vector<Individual> select_active(const std::vector<Individual>& dominant, std::size_t n_active) {
  return least_crowded_members(dominant, n_active);
}

}  // namespace amtcal::calib::opt
