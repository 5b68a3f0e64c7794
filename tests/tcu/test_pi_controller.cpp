// PI with anti-windup (baseline of Table 3.7, core of the current loop).
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/tcu/pi_controller.hpp"

using amtcal::tcu::PiParams;
using amtcal::tcu::PiState;

TEST(PiController, IntegralActionRemovesSteadyStateErrorOnAFirstOrderPlant) {
  // y' = (-y + 2 u) / 0.05 s; reference 1 -> y = 1 needs u = 0.5, which only the integral gives.
  const PiParams p{0.5F, 20.0F, -1.0F, 1.0F};
  PiState st{};
  amtcal::tcu::pi_init(st);
  double y = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const float u = amtcal::tcu::pi_step(st, p, static_cast<float>(1.0 - y), 0.0F);
    for (int j = 0; j < 10; ++j) {
      y += 1e-4 * (-y + 2.0 * u) / 0.05;
    }
  }
  EXPECT_NEAR(y, 1.0, 1e-3);
  EXPECT_NEAR(st.integral, 0.5F, 1e-3F);
}

TEST(PiController, AntiWindupLeavesSaturationImmediately) {
  const PiParams p{0.2F, 50.0F, -1.0F, 1.0F};
  PiState st{};
  amtcal::tcu::pi_init(st);
  for (int k = 0; k < 5000; ++k) {
    EXPECT_LE(amtcal::tcu::pi_step(st, p, 10.0F, 0.0F), 1.0F);
  }
  // Without anti-windup the integral would be 50 * 10 * 5 s = 2500.
  EXPECT_LE(st.integral, 1.0F);
  // A reversed error brings the output out of saturation in the same step.
  EXPECT_LT(amtcal::tcu::pi_step(st, p, -1.0F, 0.0F), 1.0F);
}

TEST(PiController, FeedforwardCountsForSaturation) {
  const PiParams p{1.0F, 100.0F, -2.0F, 2.0F};
  PiState st{};
  amtcal::tcu::pi_init(st);
  for (int k = 0; k < 1000; ++k) {
    EXPECT_FLOAT_EQ(amtcal::tcu::pi_step(st, p, 0.5F, 5.0F), 2.0F);
  }
  EXPECT_LE(st.integral, 1e-6F);  // the feedforward alone saturates: nothing to integrate
}

TEST(PiController, NonFiniteErrorKeepsStateFinite) {
  const PiParams p{1.0F, 10.0F, -1.0F, 1.0F};
  PiState st{};
  amtcal::tcu::pi_init(st);
  const float u = amtcal::tcu::pi_step(st, p, std::nanf(""), std::nanf(""));
  EXPECT_TRUE(std::isfinite(u));
  EXPECT_TRUE(std::isfinite(st.integral));
}
