// Timing statistics of a periodic loop: the period error |t_k - t_(k-1) - T| and the
// wake-up latency t_k - scheduled_k of every cycle, with their maximum and percentiles.
#ifndef AMTCAL_BUS_PERIOD_STATS_HPP
#define AMTCAL_BUS_PERIOD_STATS_HPP

#include <cstddef>
#include <vector>

namespace amtcal::bus {

class SampleStats {
 public:
  void reserve(std::size_t n) { samples_.reserve(n); }
  void add(double value) { samples_.push_back(value); }
  std::size_t count() const { return samples_.size(); }
  /// 0 when empty.
  double max() const;
  double mean() const;
  /// Nearest-rank percentile, q in [0, 100]: the smallest sample with at least q % of the
  /// samples at or below it (q = 99.9 over 60,000 samples: the 59,940th smallest).
  double percentile(double q) const;

 private:
  std::vector<double> samples_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_PERIOD_STATS_HPP
