// Polynomial mutation (Deb & Goyal 1996) in the bounded form of Deb's NSGA-II reference
// code: each variable mutates with probability `rate`; the perturbation's distribution
// shrinks near the bounds so the result stays inside them (then clipped for rounding).
#ifndef AMTCAL_CALIB_OPT_POLYNOMIAL_MUTATION_HPP
#define AMTCAL_CALIB_OPT_POLYNOMIAL_MUTATION_HPP

#include <string>

#include "amtcal/calib/opt/problem.hpp"
#include "amtcal/calib/opt/random.hpp"

namespace amtcal::calib::opt {

struct PolynomialMutationSettings {
  double rate = 0.0;                                  ///< per-variable probability; 0 means 1/n
  double eta = 20.0;                                  ///< distribution index
  void validate(const std::string& algorithm) const;  ///< throws std::invalid_argument
};

/// Mutates x in place; returns how many variables changed.
std::size_t polynomial_mutation(Vector& x, const Bounds& bounds, const PolynomialMutationSettings& settings,
                                Random& rng);

/// Clips every variable into [lower, upper].
void clip_to_bounds(Vector& x, const Bounds& bounds);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_POLYNOMIAL_MUTATION_HPP
