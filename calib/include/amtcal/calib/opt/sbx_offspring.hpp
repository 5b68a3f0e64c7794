// The offspring step NSGA-II and SPEA2 share: pairs of mating-selected parents, SBX, then
// polynomial mutation of both children; only children that are new.
#ifndef AMTCAL_CALIB_OPT_SBX_OFFSPRING_HPP
#define AMTCAL_CALIB_OPT_SBX_OFFSPRING_HPP

#include <cstddef>
#include <functional>
#include <vector>

#include "amtcal/calib/opt/individual.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"
#include "amtcal/calib/opt/sbx_crossover.hpp"

namespace amtcal::calib::opt {

/// Draws per child before the offspring step gives up filling the batch.
inline constexpr std::size_t kOffspringDrawsPerChild = 100;

/// Up to n children, each as `prepare` maps it onto the decision space (bounds and grid) and
/// different from every member of `pool` and every earlier child. A pair without crossover
/// and mutation copies its parents, and on a grid neighbouring children round to one point:
/// such a copy costs an evaluation, adds nothing and takes a population place (evaluated, the
/// copies cost NSGA-II 40 % of its median hypervolume on ZDT2, docs/MOO.md). Fewer than n children only
/// when kOffspringDrawsPerChild * n draws find no more new points (a converged pool on a
/// coarse grid). `select` returns the index in pool of the next parent.
std::vector<Vector> sbx_offspring(const std::vector<Individual>& pool, std::size_t n,
                                  const std::function<std::size_t()>& select, const SbxSettings& crossover,
                                  const PolynomialMutationSettings& mutation, const Bounds& bounds,
                                  const std::function<Vector(Vector)>& prepare, Random& rng);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SBX_OFFSPRING_HPP
