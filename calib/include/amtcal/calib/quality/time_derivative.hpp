// Time derivative of a sampled signal: central differences inside, one-sided at both ends.
// Shared by the shift-quality evaluator (jerk) and the output-speed acceleration.
#ifndef AMTCAL_CALIB_TIME_DERIVATIVE_HPP
#define AMTCAL_CALIB_TIME_DERIVATIVE_HPP

#include <vector>

namespace amtcal::calib {

/// dv/dt at every sample of t (at least 2 samples, t strictly increasing, v as long as t).
std::vector<double> time_derivative(const std::vector<double>& t, const std::vector<double>& v);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TIME_DERIVATIVE_HPP
