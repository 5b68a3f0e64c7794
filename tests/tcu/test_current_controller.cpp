// Inner current loop (Fig. 3.31): step to 1.2 A on the PCV coil, L = 0.01 H (Table A.2),
// R = 5 ohm, simulated exactly at 10 us sub-steps with the duty held over each 1 ms step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "actuator_test_plant.hpp"
#include "amtcal/tcu/actuator_calibration.hpp"
#include "amtcal/tcu/current_controller.hpp"

namespace {
using namespace amtcal::tcu;

struct StepResponse {
  std::vector<double> mean_A;  // per 1 ms step, the coil current averaged over the step
  std::vector<double> duty;
};

StepResponse step_response(const CurrentControllerParams& p, double target_A, double battery_V, double coil_R,
                           int steps) {
  CurrentControllerState st{};
  current_controller_init(st);
  amtcal_test::RlCoil coil;
  coil.resistance_ohm = coil_R;
  StepResponse r;
  for (int k = 0; k < steps; ++k) {
    const CurrentControllerOutput out = current_controller_step(
        st, p, static_cast<float>(target_A), static_cast<float>(coil.current_A), static_cast<float>(battery_V));
    double sum = 0.0;
    for (int j = 0; j < 100; ++j) {
      coil.advance(out.duty * battery_V, 1e-5);
      sum += coil.current_A;
    }
    r.mean_A.push_back(sum / 100.0);
    r.duty.push_back(out.duty);
  }
  return r;
}

/// Average over 25 ms: exactly three periods of the 120 Hz dither, so the dither cancels.
double window_mean(const std::vector<double>& x, int end) {
  double s = 0.0;
  for (int k = end - 25; k < end; ++k) {
    s += x[static_cast<size_t>(k)];
  }
  return s / 25.0;
}

double window_peak_to_peak(const std::vector<double>& x, int end) {
  const auto first = x.begin() + (end - 25);
  const auto last = x.begin() + end;
  return *std::max_element(first, last) - *std::min_element(first, last);
}

}  // namespace

TEST(CurrentController, StepTo1p2ASettlesWithin30msWithDither) {
  const CurrentControllerParams p = default_actuator_calibration().pcv_current;
  ASSERT_GT(p.dither_amplitude_A, 0.0F);
  ASSERT_FLOAT_EQ(p.dither_frequency_Hz, 120.0F);
  const StepResponse r = step_response(p, 1.2, 13.5, 5.0, 200);
  // Settled: the dither-period mean stays within +-2 % of 1.2 A from 30 ms on.
  for (int end = 30; end <= 200; ++end) {
    EXPECT_NEAR(window_mean(r.mean_A, end), 1.2, 0.024) << "window ending at " << end << " ms";
  }
  // Dither present: peak-to-peak of the 1 ms means at least the dither amplitude.
  EXPECT_GT(window_peak_to_peak(r.mean_A, 200), p.dither_amplitude_A);
  EXPECT_LT(window_peak_to_peak(r.mean_A, 200), 4.0 * p.dither_amplitude_A);
  for (double d : r.duty) {
    EXPECT_LE(std::fabs(d), 1.0);
  }
}

TEST(CurrentController, BatteryVoltageIsCompensated) {
  const CurrentControllerParams p = default_actuator_calibration().pcv_current;
  const StepResponse low = step_response(p, 1.2, 10.0, 5.0, 120);
  const StepResponse high = step_response(p, 1.2, 16.0, 5.0, 120);
  EXPECT_NEAR(window_mean(low.mean_A, 120), 1.2, 0.024);
  EXPECT_NEAR(window_mean(high.mean_A, 120), 1.2, 0.024);
  EXPECT_GT(low.duty.back() + low.duty[low.duty.size() - 2], high.duty.back() + high.duty[high.duty.size() - 2]);
}

TEST(CurrentController, IntegralCorrectsAWarmCoil) {
  // Coil resistance 6.5 ohm (hot copper) against the 5 ohm feedforward: the PI takes over.
  const CurrentControllerParams p = default_actuator_calibration().pcv_current;
  const StepResponse r = step_response(p, 1.2, 13.5, 6.5, 200);
  for (int end = 60; end <= 200; ++end) {
    EXPECT_NEAR(window_mean(r.mean_A, end), 1.2, 0.024) << end;
  }
}

TEST(CurrentController, ZeroTargetDischargesWithReverseVoltage) {
  const CurrentControllerParams p = default_actuator_calibration().pcv_current;
  CurrentControllerState st{};
  current_controller_init(st);
  const CurrentControllerOutput out = current_controller_step(st, p, 0.0F, 1.5F, 13.5F);
  EXPECT_LT(out.duty, 0.0F);
  EXPECT_GE(out.duty, -1.0F);
}

TEST(CurrentController, NonFiniteInputsGiveFiniteDuty) {
  const CurrentControllerParams p = default_actuator_calibration().pcv_current;
  CurrentControllerState st{};
  current_controller_init(st);
  for (int k = 0; k < 10; ++k) {
    const CurrentControllerOutput out = current_controller_step(st, p, std::nanf(""), std::nanf(""), std::nanf(""));
    EXPECT_TRUE(std::isfinite(out.duty));
    EXPECT_LE(std::fabs(out.duty), 1.0F);
  }
  const CurrentControllerOutput big = current_controller_step(st, p, 100.0F, 0.0F, 13.5F);
  EXPECT_LE(big.reference_A, p.current_limit_A + p.dither_amplitude_A);
}

TEST(CurrentController, DitherIsA120HzSineOfTheCalibratedAmplitude) {
  // With the coil loop open (NaN measurement: feedforward only) the reference is the target
  // plus A_d sin(2 pi 120 t); compare against std::sin at every step of 100 ms.
  CurrentControllerParams p = default_actuator_calibration().pcv_current;
  p.dither_amplitude_A = 0.1F;
  CurrentControllerState st{};
  current_controller_init(st);
  for (int k = 1; k <= 100; ++k) {
    const CurrentControllerOutput out = current_controller_step(st, p, 1.0F, 1.0F, 13.5F);
    const double expected = 1.0 + 0.1 * std::sin(2.0 * 3.14159265358979 * 120.0 * k * 1e-3);
    EXPECT_NEAR(out.reference_A, expected, 2e-5) << k;
  }
}
