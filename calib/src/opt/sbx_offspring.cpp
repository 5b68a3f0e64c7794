#include "amtcal/calib/opt/sbx_offspring.hpp"

namespace amtcal::calib::opt {

std::vector<Vector> sbx_offspring(const std::vector<Individual>& pool, std::size_t n,
                                  const std::function<std::size_t()>& select, const SbxSettings& crossover,
                                  const PolynomialMutationSettings& mutation, const Bounds& bounds, Random& rng) {
  std::vector<Vector> children;
  children.reserve(n);
  while (children.size() < n) {
    const Individual& p1 = pool[select()];
    const Individual& p2 = pool[select()];
    auto [c1, c2] = sbx_crossover(p1.x, p2.x, bounds, crossover, rng);
    polynomial_mutation(c1, bounds, mutation, rng);
    polynomial_mutation(c2, bounds, mutation, rng);
    children.push_back(std::move(c1));
    children.push_back(std::move(c2));
  }
  return children;
}

}  // namespace amtcal::calib::opt
