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
  const std::size_t objectives = f[0].size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < objectives; ++i) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a][i] < f[b][i]; });
    const double range = f[order.back()][i] - f[order.front()][i];
    // The first and the last in sorted order are the boundaries (eq. 5.6: infinite); among
    // equal values the sort keeps index order, so exactly one of them is the boundary.
    distance[order.front()] = inf;
    distance[order.back()] = inf;
    if (!(range > 0.0)) continue;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      double& d = distance[order[k]];
      if (d != inf) d += (f[order[k + 1]][i] - f[order[k - 1]][i]) / range;  // eq. 5.5: normalized gap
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
