#include "amtcal/calib/quality/shuffle.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace amtcal::calib {

ShuffleCriteria evaluate_shuffle(const std::vector<double>& t, const std::vector<double>& a, double from_s,
                                 double window_s) {
  if (t.size() != a.size()) throw std::invalid_argument("shuffle: time and acceleration differ in length");
  ShuffleCriteria c;
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), from_s) - t.begin());
  const auto end = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), from_s + window_s) - t.begin());
  if (end < first + 3) return c;
  c.window_ms = 1e3 * (t[end - 1] - t[first]);
  const auto [lo, hi] =
      std::minmax_element(a.begin() + static_cast<std::ptrdiff_t>(first), a.begin() + static_cast<std::ptrdiff_t>(end));
  c.peak_to_peak_m_s2 = *hi - *lo;

  // Settled level: the mean of the last third.
  const std::size_t tail = first + 2 * (end - first) / 3;
  double level = 0.0;
  for (std::size_t i = tail; i < end; ++i) level += a[i];
  level /= static_cast<double>(end - tail);

  // Local extrema of the deviation (turns of the slope's sign).
  std::vector<double> when, dev;
  for (std::size_t i = first + 1; i + 1 < end; ++i) {
    const double d0 = a[i] - a[i - 1], d1 = a[i + 1] - a[i];
    if ((d0 > 0.0 && d1 <= 0.0) || (d0 < 0.0 && d1 >= 0.0)) {
      when.push_back(t[i]);
      dev.push_back(a[i] - level);
    }
  }
  if (dev.empty()) return c;
  double largest = 0.0;
  for (double d : dev) largest = std::max(largest, std::abs(d));
  // Half-cycles: extrema above the noise floor, alternating in sign (of several on one side of the
  // level, a ripple riding on the mode, the largest counts).
  std::vector<double> tk, pk, sk;
  for (std::size_t k = 0; k < dev.size(); ++k) {
    if (!(std::abs(dev[k]) >= 0.02 * largest) || dev[k] == 0.0) continue;
    const double sign = dev[k] > 0.0 ? 1.0 : -1.0;
    if (!sk.empty() && sk.back() == sign) {
      if (std::abs(dev[k]) > pk.back()) {
        tk.back() = when[k];
        pk.back() = std::abs(dev[k]);
      }
      continue;
    }
    tk.push_back(when[k]);
    pk.push_back(std::abs(dev[k]));
    sk.push_back(sign);
  }
  c.extrema = static_cast<int>(tk.size());
  if (tk.size() >= 2) c.mode_hz = 0.5 * static_cast<double>(tk.size() - 1) / (tk.back() - tk.front());
  if (tk.size() >= 3) {
    // Least squares of ln|p| = c0 - t / tau.
    double st = 0.0, sp = 0.0, stt = 0.0, stp = 0.0;
    const double n = static_cast<double>(tk.size());
    for (std::size_t k = 0; k < tk.size(); ++k) {
      const double lp = std::log(pk[k]);
      st += tk[k];
      sp += lp;
      stt += tk[k] * tk[k];
      stp += tk[k] * lp;
    }
    const double slope = (n * stp - st * sp) / (n * stt - st * st);
    if (slope < 0.0) c.decay_ms = -1e3 / slope;
  }
  return c;
}

}  // namespace amtcal::calib
