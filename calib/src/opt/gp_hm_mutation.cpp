#include "amtcal/calib/opt/gp_hm_mutation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "amtcal/calib/opt/polynomial_mutation.hpp"

namespace amtcal::calib::opt {

void GpHmSettings::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("GP-HM setting " + what);
  };
  require(eta >= 0.0, "eta must be >= 0");
  require(gaussian_scale > 0.0, "gaussian_scale must be > 0");
  require(xm >= 0.0 && xm <= 1.0, "xm must be in [0, 1]");
  require(ym >= 0.0 && ym <= xm, "ym must be in [0, xm]");
  require(min_mutation_probability >= 0.0 && min_mutation_probability <= 1.0,
          "min_mutation_probability must be in [0, 1] (0 = 1/n)");
  require(p >= 0.0 && (1.0 + p) * min_mutation_probability <= 1.0,
          "p must be >= 0 with (1 + p) * min_mutation_probability <= 1");
}

double gp_hm_mutation_probability(double progress, double min_pm, double p) {
  if (progress <= 0.5) return (1.0 + p) * min_pm - 2.0 * p * min_pm * progress;  // eq. 5.15
  return min_pm;
}

double gp_hm_switch(double progress, double fit, double min_fit, double max_fit, double xm, double ym) {
  const double fitness_factor = max_fit > min_fit ? (fit - min_fit) / (max_fit - min_fit) : 1.0;
  return (xm - ym * progress) * fitness_factor;  // eq. 5.14
}

double gp_hm_polynomial_delta(double r, double c, double yd, double yu, double eta) {
  const double room = std::max(yu - c, c - yd) / (yu - yd);
  const double power = 1.0 / (eta + 1.0);
  if (r < 0.5) return std::pow(2.0 * r + (1.0 - 2.0 * r) * std::pow(room, eta + 1.0), power) - 1.0;  // eq. 5.12
  return 1.0 - std::pow(2.0 * (1.0 - r) + 2.0 * (r - 0.5) * std::pow(room, eta + 1.0), power);
}

MutationMode gp_hm_mutate(Vector& x, const Bounds& bounds, double asp, double pm, const GpHmSettings& settings,
                          Random& rng) {
  const MutationMode mode = rng.uniform() < asp ? MutationMode::gaussian : MutationMode::polynomial;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!rng.bernoulli(pm)) continue;
    const double yd = bounds.lower[j];
    const double yu = bounds.upper[j];
    if (yu <= yd) continue;
    const double delta = mode == MutationMode::gaussian
                             ? settings.gaussian_scale * rng.normal()
                             : gp_hm_polynomial_delta(rng.uniform(), x[j], yd, yu, settings.eta);
    x[j] += delta * (yu - yd);  // eq. 5.11
  }
  clip_to_bounds(x, bounds);
  return mode;
}

}  // namespace amtcal::calib::opt
