#include "amtcal/calib/opt/sbx_crossover.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void SbxSettings::validate(const std::string& algorithm) const {
  require_setting(probability >= 0.0 && probability <= 1.0, algorithm, "crossover probability", "in [0, 1]");
  require_setting(eta >= 0.0, algorithm, "crossover eta", ">= 0");
}

namespace {
// The spread factor for one side of the parents (Deb's bounded SBX): `room` is the distance
// from the nearer parent to its bound, `gap` the parents' distance.
double spread(double u, double room, double gap, double eta) {
  const double beta = 1.0 + 2.0 * room / gap;
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  if (u <= 1.0 / alpha) return std::pow(u * alpha, 1.0 / (eta + 1.0));
  return std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}
}  // namespace

std::pair<Vector, Vector> sbx_crossover(const Vector& p1, const Vector& p2, const Bounds& bounds,
                                        const SbxSettings& settings, Random& rng) {
  Vector c1 = p1;
  Vector c2 = p2;
  if (!rng.bernoulli(settings.probability)) return {c1, c2};
  for (std::size_t j = 0; j < p1.size(); ++j) {
    if (!rng.bernoulli(0.5)) continue;
    if (std::fabs(p1[j] - p2[j]) <= 1e-14) continue;
    const double y1 = std::min(p1[j], p2[j]);
    const double y2 = std::max(p1[j], p2[j]);
    const double lo = bounds.lower[j];
    const double hi = bounds.upper[j];
    const double u = rng.uniform();
    const double b1 = spread(u, y1 - lo, y2 - y1, settings.eta);
    const double b2 = spread(u, hi - y2, y2 - y1, settings.eta);
    double v1 = std::clamp(0.5 * ((y1 + y2) - b1 * (y2 - y1)), lo, hi);
    double v2 = std::clamp(0.5 * ((y1 + y2) + b2 * (y2 - y1)), lo, hi);
    if (rng.bernoulli(0.5)) std::swap(v1, v2);
    c1[j] = v1;
    c2[j] = v2;
  }
  return {c1, c2};
}

}  // namespace amtcal::calib::opt
