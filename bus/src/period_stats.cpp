#include "amtcal/bus/period_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace amtcal::bus {

double SampleStats::max() const { return samples_.empty() ? 0.0 : *std::max_element(samples_.begin(), samples_.end()); }

double SampleStats::mean() const {
  return samples_.empty() ? 0.0 : std::accumulate(samples_.begin(), samples_.end(), 0.0) / double(samples_.size());
}

double SampleStats::percentile(double q) const {
  if (samples_.empty()) return 0.0;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const double clamped = std::min(100.0, std::max(0.0, q));
  // Nearest rank: ceil(q/100 * N), at least 1.
  const auto rank = static_cast<std::size_t>(std::ceil(clamped / 100.0 * double(sorted.size()) - 1e-9));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

}  // namespace amtcal::bus
