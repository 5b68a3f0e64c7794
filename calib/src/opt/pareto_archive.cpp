#include "amtcal/calib/opt/pareto_archive.hpp"

#include "amtcal/calib/opt/nondominated_sort.hpp"

namespace amtcal::calib::opt {

namespace {
bool contains_objectives(const std::vector<Individual>& set, const Vector& f) {
  for (const Individual& s : set) {
    if (s.f == f) return true;
  }
  return false;
}
}  // namespace

std::vector<Individual> pareto_filter(const std::vector<Individual>& pop) {
  std::vector<Individual> out;
  for (std::size_t i : nondominated_indices(objectives_of(pop))) {
    if (!contains_objectives(out, pop[i].f)) out.push_back(pop[i]);
  }
  return out;
}

std::vector<Individual> pareto_merge(const std::vector<Individual>& a, const std::vector<Individual>& b) {
  std::vector<Individual> all = a;
  all.insert(all.end(), b.begin(), b.end());
  return pareto_filter(all);
}

std::vector<Vector> combined_front(const std::vector<std::vector<Vector>>& fronts) {
  std::vector<Individual> all;
  for (const std::vector<Vector>& front : fronts) {
    for (const Vector& f : front) all.push_back({{}, f});
  }
  return objectives_of(pareto_filter(all));
}

}  // namespace amtcal::calib::opt
