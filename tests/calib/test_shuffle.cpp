// Shuffle criterion against a damped sinusoid with known amplitude, frequency and decay.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "amtcal/calib/quality/shuffle.hpp"

using amtcal::calib::evaluate_shuffle;
using amtcal::calib::ShuffleCriteria;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct DampedSine {
  double level_m_s2 = 0.4, amplitude_m_s2 = 3.0, hz = 4.0, tau_s = 0.25, start_s = 1.0;
  double at(double t) const {
    if (t < start_s) return level_m_s2;
    const double x = t - start_s;
    return level_m_s2 + amplitude_m_s2 * std::exp(-x / tau_s) * std::sin(2.0 * kPi * hz * x);
  }
};

}  // namespace

TEST(Shuffle, DampedSineGivesItsFrequencyDecayAndPeakToPeak) {
  const DampedSine d;
  std::vector<double> t, a;
  for (int k = 0; k <= 3000; ++k) {
    t.push_back(1e-3 * k);
    a.push_back(d.at(t.back()));
  }
  const ShuffleCriteria c = evaluate_shuffle(t, a, d.start_s, 1.5);
  EXPECT_NEAR(c.window_ms, 1500.0, 1e-9);
  ASSERT_TRUE(c.mode_hz.has_value());
  EXPECT_NEAR(*c.mode_hz, d.hz, 0.05 * d.hz);
  ASSERT_TRUE(c.decay_ms.has_value());
  // The extrema of e^(-x/tau) sin(w x) lie on the envelope times a constant: the fit gives tau.
  EXPECT_NEAR(*c.decay_ms, 1e3 * d.tau_s, 0.05 * 1e3 * d.tau_s);
  // Peak to peak: the first maximum (x at tan(w x) = w tau) minus the first minimum half a period later.
  const double w = 2.0 * kPi * d.hz;
  const double x1 = std::atan(w * d.tau_s) / w;
  const double peak = d.amplitude_m_s2 * std::exp(-x1 / d.tau_s) * std::sin(w * x1);
  const double trough = d.amplitude_m_s2 * std::exp(-(x1 + 0.5 / d.hz) / d.tau_s) * std::sin(w * x1 + kPi);
  EXPECT_NEAR(c.peak_to_peak_m_s2, peak - trough, 0.01);
}

TEST(Shuffle, ASteadyAccelerationHasNoModeAndAStepNoDecay) {
  std::vector<double> t, a;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(1e-3 * k);
    a.push_back(0.7);
  }
  const ShuffleCriteria c = evaluate_shuffle(t, a, 0.0, 1.0);
  EXPECT_EQ(c.peak_to_peak_m_s2, 0.0);
  EXPECT_FALSE(c.mode_hz.has_value());
  EXPECT_FALSE(c.decay_ms.has_value());
  EXPECT_THROW(evaluate_shuffle(t, std::vector<double>(3, 0.0), 0.0, 1.0), std::invalid_argument);
  // Nothing after from_s: an empty window.
  EXPECT_EQ(evaluate_shuffle(t, a, 5.0, 1.0).window_ms, 0.0);
}
