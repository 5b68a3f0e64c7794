#include <gtest/gtest.h>

#include <limits>

#include "amtcal/tcu/tcu.hpp"

using namespace amtcal::tcu;

TEST(TcuStep, CommandsTheDeEnergizedSafeStateWhileNoControllerIsWired) {
  TcuState st{};
  tcu_init(st);
  TcuInputs in{};
  in.sensors.battery_voltage_V = 13.5F;
  in.sensors.gear_position_mm = std::numeric_limits<float>::quiet_NaN();
  const TcuOutputs out = tcu_step(st, default_calibration(), in);
  EXPECT_EQ(out.pcv1_duty, 0.0F);
  EXPECT_EQ(out.pcv2_duty, 0.0F);
  EXPECT_EQ(out.clutch_valve_duty, 0.0F);
  EXPECT_FALSE(out.sv1_on);
  EXPECT_FALSE(out.sv2_on);
  EXPECT_FALSE(out.torque_intervention_active);
  EXPECT_EQ(st.step_count, 1U);
  EXPECT_EQ(st.conditioned.gear_position_mm, 0.0F);  // NaN replaced
}

TEST(TcuStep, StepCounterCountsMilliseconds) {
  TcuState st{};
  tcu_init(st);
  const TcuInputs in{};
  for (int i = 0; i < 1500; ++i) {
    (void)tcu_step(st, default_calibration(), in);
  }
  EXPECT_EQ(st.step_count, 1500U);
  EXPECT_FLOAT_EQ(static_cast<float>(st.step_count) * kStepTime_s, 1.5F);
}
