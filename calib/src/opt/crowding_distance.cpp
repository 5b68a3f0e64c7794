#include "amtcal/calib/opt/crowding_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace amtcal::calib::opt {

Vector crowding_distance(const std::vector<Vector>& f) {
  const std::size_t n = f.size();
  const double inf = std::numeric_limits<double>::infinity();
  Vector distance(n, 0.0);
  if (n == 0) return distance;
  const std::size_t k = f[0].size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < k; ++i) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a][i] < f[b][i]; });
    const double lo = f[order.front()][i];
    const double hi = f[order.back()][i];
    const double range = hi - lo;
    // Walk groups of equal values: their strict neighbours are the previous and next group (eq. 5.6).
    std::size_t g = 0;
    while (g < n) {
      std::size_t e = g;
      while (e + 1 < n && f[order[e + 1]][i] == f[order[g]][i]) ++e;
      const double v = f[order[g]][i];
      const bool boundary = v == lo || v == hi;
      for (std::size_t j = g; j <= e; ++j) {
        double& d = distance[order[j]];
        if (boundary) {
          d = inf;
        } else if (d != inf) {
          d += (f[order[e + 1]][i] - f[order[g - 1]][i]) / range;  // eq. 5.5: normalized by fmax - fmin
        }
      }
      g = e + 1;
    }
  }
  return distance;
}

Vector finite_crowding_distance(const std::vector<Vector>& f) {
  Vector d = crowding_distance(f);
  double largest = 0.0;
  bool any_finite = false;
  for (double v : d) {
    if (std::isfinite(v)) {
      largest = std::max(largest, v);
      any_finite = true;
    }
  }
  // §5.1.3: boundary individuals get twice the largest finite value; without any finite value
  // (all are boundaries) nothing distinguishes them, so all get the same value.
  // (An interior value is a sum of positive gaps, so `largest` is positive when any is finite.)
  const double boundary = any_finite ? 2.0 * largest : 1.0;
  for (double& v : d) {
    if (!std::isfinite(v)) v = boundary;
  }
  return d;
}

std::vector<std::size_t> least_crowded(const Vector& distance, std::size_t n) {
  std::vector<std::size_t> order(distance.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return distance[a] > distance[b]; });
  if (order.size() > n) order.resize(n);
  return order;
}

}  // namespace amtcal::calib::opt
