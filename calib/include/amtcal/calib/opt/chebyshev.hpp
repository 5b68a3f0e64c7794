// Chebyshev (Tchebycheff) scalarization, thesis eq. 5.9: g(x | λ, z*) = max_i λ_i |f_i(x) − z*_i|,
// with the self-adaptive weights of §5.1.4: at the clone all weighted deviations are equal.
#ifndef AMTCAL_CALIB_OPT_CHEBYSHEV_HPP
#define AMTCAL_CALIB_OPT_CHEBYSHEV_HPP

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// eq. 5.9.
double chebyshev(const Vector& f, const Vector& lambda, const Vector& z_star);

/// λ_i ∝ 1 / |f_i − z*_i|, normalized to sum 1. A deviation below `min_deviation` is raised
/// to it, so a clone sitting on the ideal point of one objective gets a large, finite weight.
Vector chebyshev_weights(const Vector& f, const Vector& z_star, double min_deviation);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_CHEBYSHEV_HPP
