// The one random-number source of the optimizers: an explicitly seeded 64-bit Mersenne
// Twister with the distributions written out here, so a seed gives the same sequence on
// every platform and standard library (std:: distributions are implementation-defined).
#ifndef AMTCAL_CALIB_OPT_RANDOM_HPP
#define AMTCAL_CALIB_OPT_RANDOM_HPP

#include <cmath>
#include <cstdint>
#include <random>

namespace amtcal::calib::opt {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t r = engine_();
    while (r >= limit) r = engine_();
    return r % n;
  }
  bool bernoulli(double p) { return uniform() < p; }
  /// Standard normal by Box-Muller (one value per call; simple and reproducible).
  double normal() {
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// A seed for a child generator (e.g. one per run or per operating point).
  std::uint64_t split() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_RANDOM_HPP
