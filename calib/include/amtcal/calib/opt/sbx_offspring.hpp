// The offspring step NSGA-II and SPEA2 share: pairs of mating-selected parents, SBX, then
// polynomial mutation of both children.
#ifndef AMTCAL_CALIB_OPT_SBX_OFFSPRING_HPP
#define AMTCAL_CALIB_OPT_SBX_OFFSPRING_HPP

#include <cstddef>
#include <functional>
#include <vector>

#include "amtcal/calib/opt/individual.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"
#include "amtcal/calib/opt/sbx_crossover.hpp"

namespace amtcal::calib::opt {

/// n (even) children; `select` returns the index in pool of the next parent.
std::vector<Vector> sbx_offspring(const std::vector<Individual>& pool, std::size_t n,
                                  const std::function<std::size_t()>& select, const SbxSettings& crossover,
                                  const PolynomialMutationSettings& mutation, const Bounds& bounds, Random& rng);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SBX_OFFSPRING_HPP
