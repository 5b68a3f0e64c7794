#include "amtcal/calib/opt/sbx_offspring.hpp"

#include <set>

namespace amtcal::calib::opt {

std::vector<Vector> sbx_offspring(const std::vector<Individual>& pool, std::size_t n,
                                  const std::function<std::size_t()>& select, const SbxSettings& crossover,
                                  const PolynomialMutationSettings& mutation, const Bounds& bounds,
                                  const std::function<Vector(Vector)>& prepare, Random& rng) {
  std::set<Vector> known;
  for (const Individual& p : pool) known.insert(p.x);
  std::vector<Vector> children;
  children.reserve(n);
  const std::size_t max_draws = kOffspringDrawsPerChild * n;
  for (std::size_t draws = 0; children.size() < n && draws < max_draws; draws += 2) {
    const Individual& p1 = pool[select()];
    const Individual& p2 = pool[select()];
    auto [c1, c2] = sbx_crossover(p1.x, p2.x, bounds, crossover, rng);
    polynomial_mutation(c1, bounds, mutation, rng);
    polynomial_mutation(c2, bounds, mutation, rng);
    for (Vector* c : {&c1, &c2}) {
      Vector x = prepare(std::move(*c));
      if (children.size() < n && known.insert(x).second) children.push_back(std::move(x));
    }
  }
  return children;
}

}  // namespace amtcal::calib::opt
