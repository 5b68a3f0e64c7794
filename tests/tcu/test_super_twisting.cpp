// Super-twisting law (eq. 3.5-3.10) on a perturbed double integrator x'' = b u + d(t) with a
// bounded matched disturbance; the controller runs at the TCU's 1 ms step, the plant at 10 us.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "amtcal/tcu/super_twisting.hpp"

namespace {
using amtcal::tcu::SuperTwistingParams;
using amtcal::tcu::SuperTwistingState;

struct Trace {
  double max_abs_u = 0.0;
  double reach_time_s = -1.0;   // from here on |s| <= band until the end (finite-time reaching)
  double max_abs_s_late = 0.0;  // max |s| over the last second
};

// b = 2000 mm/s^2 per unit u; d = 300 sin(2 pi 2 t) mm/s^2 (|d| <= 0.15 b, |d'| <= 3770 mm/s^3).
// s = x' + c1 x + c2 x^3 (eq. 3.1) with x in mm, exact x' from the plant (the differentiator is
// tested on its own).
Trace simulate(const SuperTwistingParams& p, double x0_mm, double v0_mm_s, double band, double duration_s) {
  const double b = 2000.0;
  const float c1 = 5.0F;
  const float c2 = 0.5F;
  SuperTwistingState st{};
  amtcal::tcu::super_twisting_init(st);
  double x = x0_mm;
  double v = v0_mm_s;
  Trace tr;
  const int steps = static_cast<int>(duration_s * 1000.0);
  for (int k = 0; k < steps; ++k) {
    const float s = amtcal::tcu::sliding_variable(static_cast<float>(x), static_cast<float>(v), c1, c2);
    const double t = k * 1e-3;
    if (std::fabs(s) > band) {
      tr.reach_time_s = -1.0;
    } else if (tr.reach_time_s < 0.0) {
      tr.reach_time_s = t;
    }
    if (t >= duration_s - 1.0) {
      tr.max_abs_s_late = std::max(tr.max_abs_s_late, static_cast<double>(std::fabs(s)));
    }
    const float u = amtcal::tcu::super_twisting_step(st, p, p.w_pm_s, p.lambda_pm, s);
    tr.max_abs_u = std::max(tr.max_abs_u, static_cast<double>(std::fabs(u)));
    for (int j = 0; j < 100; ++j) {
      const double tj = t + j * 1e-5;
      const double d = 300.0 * std::sin(2.0 * 3.14159265358979 * 2.0 * tj);
      v += (b * u + d) * 1e-5;
      x += v * 1e-5;
    }
  }
  std::printf("super-twisting: reached |s| <= %.1f at %.3f s, late max |s| %.3f, max |u| %.3f\n", band, tr.reach_time_s,
              tr.max_abs_s_late, tr.max_abs_u);
  return tr;
}

// In s'' = b u' + d' the gains act as k2 = b W and k1 = b lambda. W = 5 /s (5000 permille/s)
// gives k2 = 10,000 mm/s^3 > C = |d'|max = 3770; lambda = 0.08 (80 permille) per sqrt(mm/s)
// gives k1 = 160 > 1.5 sqrt(C) = 92 (Levant's classic choice; eq. 3.8 in normalized form).
SuperTwistingParams bounded_params() {
  return SuperTwistingParams{5000.0F, 80.0F, 0.5F, 400.0F, 1.0F, -1.0F, 1.0F, true};
}

}  // namespace

TEST(SuperTwisting, BoundedFormReachesSlidingSurfaceInFiniteTimeAndStays) {
  // Reaching: |s| <= 2 mm/s from some time < 1 s until the end (3 s). Once sliding, the
  // sampled super-twisting keeps |s| = O(k2 Ts^2) = 0.01 mm/s order: bound 0.1 mm/s.
  const Trace tr = simulate(bounded_params(), 3.0, 0.0, 2.0, 3.0);
  ASSERT_GE(tr.reach_time_s, 0.0) << "never reached |s| <= 2 mm/s";
  EXPECT_LT(tr.reach_time_s, 1.0);
  EXPECT_LE(tr.max_abs_s_late, 0.1);
  EXPECT_LE(tr.max_abs_u, 1.0);
}

TEST(SuperTwisting, BoundedFormFromLargeInitialErrorKeepsUWithinOne) {
  SuperTwistingParams p = bounded_params();
  p.lambda_pm = 100.0F;  // u2 alone reaches 100e-3 * sqrt(400) = 2 > 1 outside the boundary layer
  const Trace tr = simulate(p, -8.0, 200.0, 2.0, 3.0);
  EXPECT_LE(tr.max_abs_u, 1.0);
  ASSERT_GE(tr.reach_time_s, 0.0);
  EXPECT_LT(tr.reach_time_s, 1.0);
  EXPECT_LE(tr.max_abs_s_late, 0.1);
}

TEST(SuperTwisting, SimplifiedFormReachesSlidingSurface) {
  const SuperTwistingParams p{5000.0F, 80.0F, 0.5F, 400.0F, 5.0F, -1.0F, 1.0F, false};
  const Trace tr = simulate(p, 3.0, 0.0, 2.0, 3.0);
  ASSERT_GE(tr.reach_time_s, 0.0);
  EXPECT_LT(tr.reach_time_s, 1.0);
  EXPECT_LE(tr.max_abs_s_late, 0.1);
}

TEST(SuperTwisting, WithoutIntegralGainTheDisturbanceIsNotRejected) {
  // The same loop with W = 0 (root term only) cannot cancel the disturbance: s does not stay
  // in the band. Shows the test above can fail and the integral part does the work.
  SuperTwistingParams p = bounded_params();
  p.w_pm_s = 0.0F;
  p.lambda_pm = 2.0F;
  const Trace tr = simulate(p, 3.0, 0.0, 2.0, 3.0);
  EXPECT_GT(tr.max_abs_s_late, 2.0);
}

TEST(SuperTwisting, SlidingVariableIsEquation31) {
  EXPECT_FLOAT_EQ(amtcal::tcu::sliding_variable(2.0F, 3.0F, 10.0F, 0.5F), 3.0F + 20.0F + 4.0F);
}

TEST(SuperTwisting, NonFiniteSlidingVariableGivesFiniteOutput) {
  SuperTwistingState st{};
  amtcal::tcu::super_twisting_init(st);
  const SuperTwistingParams p = bounded_params();
  const float u = amtcal::tcu::super_twisting_step(st, p, p.w_pm_s, p.lambda_pm, std::nanf(""));
  EXPECT_TRUE(std::isfinite(u));
  EXPECT_TRUE(std::isfinite(st.u1));
}

TEST(SuperTwisting, OutputRangeAntiWindupStopsTheIntegralAtTheClip) {
  // One-sided stage (output in [0, 1]): a long negative s must not wind u1 far below 0, so
  // the output responds as soon as s changes sign.
  SuperTwistingParams p = bounded_params();
  p.output_min = 0.0F;
  SuperTwistingState st{};
  amtcal::tcu::super_twisting_init(st);
  for (int k = 0; k < 2000; ++k) {
    (void)amtcal::tcu::super_twisting_step(st, p, p.w_pm_s, p.lambda_pm, 50.0F);
  }
  EXPECT_GE(st.u1, -p.lambda_pm * 1e-3F * std::sqrt(50.0F) - 0.01F);
  const float u = amtcal::tcu::super_twisting_step(st, p, p.w_pm_s, p.lambda_pm, -1.0F);
  EXPECT_GT(u, 0.0F);
}
