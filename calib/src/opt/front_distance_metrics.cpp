#include "amtcal/calib/opt/front_distance_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace amtcal::calib::opt {

namespace {
// Mean over `from` of the (scaled) Euclidean distance to the nearest member of `to`.
double mean_nearest_distance(const std::vector<Vector>& from, const std::vector<Vector>& to, const Vector& scale) {
  if (from.empty() || to.empty()) throw std::invalid_argument("front distance metric of an empty set");
  double sum = 0.0;
  for (const Vector& a : from) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vector& b : to) {
      double d2 = 0.0;
      for (std::size_t m = 0; m < a.size(); ++m) {
        const double diff = (a[m] - b[m]) / scale[m];
        d2 += diff * diff;
      }
      best = std::min(best, d2);
    }
    sum += std::sqrt(best);
  }
  return sum / static_cast<double>(from.size());
}
}  // namespace

double igd(const std::vector<Vector>& obtained, const std::vector<Vector>& reference) {
  if (reference.empty()) throw std::invalid_argument("IGD needs a reference front");
  return mean_nearest_distance(reference, obtained, Vector(reference[0].size(), 1.0));
}

double convergence_metric(const std::vector<Vector>& obtained, const std::vector<Vector>& reference_set) {
  if (reference_set.empty()) throw std::invalid_argument("convergence metric needs a reference set");
  const std::size_t k = reference_set[0].size();
  Vector scale(k, 1.0);
  for (std::size_t m = 0; m < k; ++m) {
    double lo = reference_set[0][m];
    double hi = lo;
    for (const Vector& p : reference_set) {
      lo = std::min(lo, p[m]);
      hi = std::max(hi, p[m]);
    }
    if (hi > lo) scale[m] = hi - lo;  // eq. 5.17: f_max − f_min of P*
  }
  return mean_nearest_distance(obtained, reference_set, scale);  // eq. 5.18
}

}  // namespace amtcal::calib::opt
