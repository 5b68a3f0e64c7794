#include "amtcal/calib/opt/polynomial_mutation.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void PolynomialMutationSettings::validate(const std::string& algorithm) const {
  require_setting(rate >= 0.0 && rate <= 1.0, algorithm, "mutation rate", "in [0, 1] (0 = 1/n)");
  require_setting(eta >= 0.0, algorithm, "mutation eta", ">= 0");
}

void clip_to_bounds(Vector& x, const Bounds& bounds) {
  for (std::size_t j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], bounds.lower[j], bounds.upper[j]);
}

std::size_t polynomial_mutation(Vector& x, const Bounds& bounds, const PolynomialMutationSettings& settings,
                                Random& rng) {
  const double rate = settings.rate > 0.0 ? settings.rate : 1.0 / static_cast<double>(x.size());
  const double power = 1.0 / (settings.eta + 1.0);
  std::size_t changed = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!rng.bernoulli(rate)) continue;
    const double lo = bounds.lower[j];
    const double hi = bounds.upper[j];
    if (hi <= lo) continue;
    const double d1 = (x[j] - lo) / (hi - lo);
    const double d2 = (hi - x[j]) / (hi - lo);
    const double u = rng.uniform();
    double dq = 0.0;
    if (u <= 0.5) {
      const double v = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, settings.eta + 1.0);
      dq = std::pow(v, power) - 1.0;
    } else {
      const double v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, settings.eta + 1.0);
      dq = 1.0 - std::pow(v, power);
    }
    x[j] = std::clamp(x[j] + dq * (hi - lo), lo, hi);
    ++changed;
  }
  return changed;
}

}  // namespace amtcal::calib::opt
