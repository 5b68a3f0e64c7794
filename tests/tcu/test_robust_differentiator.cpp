// Robust exact differentiator (eq. 3.11-3.14) at the 1 ms step: derivative of a sine and of a
// ramp after the convergence time, with and without measurement noise. Gains from Levant's
// rule psi = 1.1 L... here psi = 2 L and theta = 2 sqrt(L) for the sine's L = |e''|max.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "amtcal/tcu/robust_differentiator.hpp"

namespace {
using amtcal::tcu::RobustDifferentiatorParams;
using amtcal::tcu::RobustDifferentiatorState;

constexpr double kPi = 3.14159265358979;

// Sine of the shift rod's size: 2 mm at 2 Hz -> |e'| <= 25.1 mm/s, L = |e''| <= 316 mm/s^2.
constexpr double kAmp_mm = 2.0;
constexpr double kOmega = 2.0 * kPi * 2.0;
constexpr double kL = kAmp_mm * kOmega * kOmega;

RobustDifferentiatorParams sine_params() {
  return RobustDifferentiatorParams{static_cast<float>(2.0 * kL), static_cast<float>(2.0 * std::sqrt(kL))};
}

/// Max |e^ - e'| over [t_conv, t_end] for e(t) = f(t) + uniform noise of +-noise_mm.
template <typename F, typename Fd>
double max_error(const RobustDifferentiatorParams& p, F f, Fd f_dot, double noise_mm, double t_conv_s, double t_end_s) {
  RobustDifferentiatorState st{};
  amtcal::tcu::robust_differentiator_init(st);
  std::mt19937 rng(7U);
  std::uniform_real_distribution<double> n(-noise_mm, noise_mm);
  double worst = 0.0;
  const int steps = static_cast<int>(t_end_s * 1000.0);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * 1e-3;
    const float e = static_cast<float>(f(t) + (noise_mm > 0.0 ? n(rng) : 0.0));
    const float d = amtcal::tcu::robust_differentiator_step(st, p, e);
    if (t >= t_conv_s) {
      worst = std::max(worst, std::fabs(d - f_dot(t)));
    }
  }
  return worst;
}

}  // namespace

TEST(RobustDifferentiator, SineDerivativeWithinBoundAfterConvergence) {
  // Discrete accuracy is O(L Ts) = 0.32 mm/s for this sine; bound 1.5 mm/s = 6 % of max |e'|.
  const double err = max_error(
      sine_params(), [](double t) { return kAmp_mm * std::sin(kOmega * t); },
      [](double t) { return kAmp_mm * kOmega * std::cos(kOmega * t); }, 0.0, 0.3, 2.0);
  EXPECT_LT(err, 1.5);
}

TEST(RobustDifferentiator, SineDerivativeWithMeasurementNoise) {
  // +-5 um noise (the sensor's 0.0061 V RMS, Fig. 3.28, is a few um): the error grows like
  // sqrt(L * noise) = 1.3 mm/s; bound 5 mm/s = 20 % of max |e'|.
  const double err = max_error(
      sine_params(), [](double t) { return kAmp_mm * std::sin(kOmega * t); },
      [](double t) { return kAmp_mm * kOmega * std::cos(kOmega * t); }, 0.005, 0.3, 2.0);
  EXPECT_LT(err, 5.0);
}

TEST(RobustDifferentiator, RampSlopeRecoveredExactlyUpToChattering) {
  // e = 3 + 40 t mm: e'' = 0, so after convergence only the discrete chattering remains.
  const double err = max_error(
      sine_params(), [](double t) { return 3.0 + 40.0 * t; }, [](double) { return 40.0; }, 0.0, 0.5, 2.0);
  EXPECT_LT(err, 1.0);
}

TEST(RobustDifferentiator, RampWithNoise) {
  const double err = max_error(
      sine_params(), [](double t) { return 3.0 + 40.0 * t; }, [](double) { return 40.0; }, 0.005, 0.5, 2.0);
  EXPECT_LT(err, 5.0);
}

TEST(RobustDifferentiator, TooSmallPsiCannotFollowTheSine) {
  // psi below L violates the convergence condition: the estimate lags visibly (the tests
  // above are not trivially satisfied).
  const RobustDifferentiatorParams weak{static_cast<float>(0.2 * kL), static_cast<float>(0.3 * std::sqrt(kL))};
  const double err = max_error(
      weak, [](double t) { return kAmp_mm * std::sin(kOmega * t); },
      [](double t) { return kAmp_mm * kOmega * std::cos(kOmega * t); }, 0.0, 0.3, 2.0);
  EXPECT_GT(err, 3.0);
}

TEST(RobustDifferentiator, NonFiniteSampleHoldsTheEstimate) {
  RobustDifferentiatorState st{};
  amtcal::tcu::robust_differentiator_init(st);
  const RobustDifferentiatorParams p = sine_params();
  for (int k = 0; k < 500; ++k) {
    (void)amtcal::tcu::robust_differentiator_step(st, p, 10.0F * 1e-3F * static_cast<float>(k));
  }
  const float d = amtcal::tcu::robust_differentiator_step(st, p, std::nanf(""));
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_NEAR(d, 10.0F, 2.0F);
}
