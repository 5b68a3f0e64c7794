// One-point recombination (MLIA, thesis §5.1.5): a cut k uniform in 1..n-1; the child takes
// variables [0, k) from the first parent and [k, n) from the second.
#ifndef AMTCAL_CALIB_OPT_ONE_POINT_CROSSOVER_HPP
#define AMTCAL_CALIB_OPT_ONE_POINT_CROSSOVER_HPP

#include "amtcal/calib/opt/problem.hpp"
#include "amtcal/calib/opt/random.hpp"

namespace amtcal::calib::opt {

/// With one variable there is no cut and the child is a copy of `head`.
Vector one_point_crossover(const Vector& head, const Vector& tail, Random& rng);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_ONE_POINT_CROSSOVER_HPP
