#include "amtcal/calib/opt/chebyshev.hpp"

#include <algorithm>
#include <cmath>

namespace amtcal::calib::opt {

double chebyshev(const Vector& f, const Vector& lambda, const Vector& z_star) {
  double g = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) g = std::max(g, lambda[i] * std::fabs(f[i] - z_star[i]));
  return g;
}

Vector chebyshev_weights(const Vector& f, const Vector& z_star, double min_deviation) {
  Vector lambda(f.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    lambda[i] = 1.0 / std::max(std::fabs(f[i] - z_star[i]), min_deviation);
    sum += lambda[i];
  }
  for (double& l : lambda) l /= sum;
  return lambda;
}

}  // namespace amtcal::calib::opt
