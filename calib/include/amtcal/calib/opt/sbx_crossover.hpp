// Simulated binary crossover (Deb & Agrawal 1995) in the bounded form of Deb's NSGA-II
// reference code: with probability `probability` per pair, each variable is crossed with
// probability 0.5; children are clipped to the bounds and swapped with probability 0.5.
#ifndef AMTCAL_CALIB_OPT_SBX_CROSSOVER_HPP
#define AMTCAL_CALIB_OPT_SBX_CROSSOVER_HPP

#include <string>
#include <utility>

#include "amtcal/calib/opt/problem.hpp"
#include "amtcal/calib/opt/random.hpp"

namespace amtcal::calib::opt {

struct SbxSettings {
  double probability = 0.9;                           ///< per pair of parents
  double eta = 20.0;                                  ///< distribution index
  void validate(const std::string& algorithm) const;  ///< throws std::invalid_argument
};

std::pair<Vector, Vector> sbx_crossover(const Vector& p1, const Vector& p2, const Bounds& bounds,
                                        const SbxSettings& settings, Random& rng);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SBX_CROSSOVER_HPP
