// Single-objective test functions with a known optimum, for the GA's tests and studies
// (FunctionProblem needs plain functions, so the shift is a fixed table).
#ifndef AMTCAL_CALIB_OPT_SINGLE_OBJECTIVE_TEST_FUNCTIONS_HPP
#define AMTCAL_CALIB_OPT_SINGLE_OBJECTIVE_TEST_FUNCTIONS_HPP

#include <cmath>
#include <stdexcept>

#include "amtcal/calib/opt/constants.hpp"
#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// Where both functions have their minimum 0: off the centre of [-5, 5]^n and [-5.12, 5.12]^n
/// and off their coding grids. Up to 4 dimensions.
inline constexpr double kTestFunctionOptimum[4] = {1.234, -2.5, 3.3, -0.7};

namespace detail {
inline void check_test_dimension(const Vector& x) {
  if (x.size() > 4) throw std::invalid_argument("test functions are defined for up to 4 dimensions");
}
}  // namespace detail

/// sum (x_i - s_i)^2: unimodal, separable.
inline Vector shifted_sphere(const Vector& x) {
  detail::check_test_dimension(x);
  double f = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) f += (x[i] - kTestFunctionOptimum[i]) * (x[i] - kTestFunctionOptimum[i]);
  return {f};
}

/// Rastrigin, 10 n + sum (z_i^2 - 10 cos(2 pi z_i)), z = x - s: a local minimum near every
/// integer offset from the optimum.
inline Vector shifted_rastrigin(const Vector& x) {
  detail::check_test_dimension(x);
  constexpr double kTwoPi = 2.0 * kPi;
  double f = 10.0 * static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double z = x[i] - kTestFunctionOptimum[i];
    f += z * z - 10.0 * std::cos(kTwoPi * z);
  }
  return {f};
}

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SINGLE_OBJECTIVE_TEST_FUNCTIONS_HPP
