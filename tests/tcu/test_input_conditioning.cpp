#include <gtest/gtest.h>

#include <limits>

#include "amtcal/tcu/input_conditioning.hpp"

using namespace amtcal::tcu;

namespace {
SensorInputs plausible() {
  return SensorInputs{20.0F, 5.0F, 0.0F, 1660.0F, 1660.0F, 480.5F, 40.0F, 0.1F, 0.2F, 0.0F, 13.5F, 0.8F};
}
}  // namespace

TEST(InputConditioning, FiniteValuesPassUnchanged) {
  InputConditioningState st{};
  input_conditioning_init(st);
  const SensorInputs raw = plausible();
  const SensorInputs out = input_conditioning_step(st, raw);
  EXPECT_EQ(out.gear_position_mm, raw.gear_position_mm);
  EXPECT_EQ(out.engine_speed_rpm, raw.engine_speed_rpm);
  EXPECT_EQ(out.longitudinal_accel_m_s2, raw.longitudinal_accel_m_s2);
  EXPECT_EQ(st.invalid_total, 0U);
}

TEST(InputConditioning, NonFiniteIsReplacedByLastGoodAndCounted) {
  InputConditioningState st{};
  input_conditioning_init(st);
  (void)input_conditioning_step(st, plausible());

  SensorInputs bad = plausible();
  bad.gear_position_mm = std::numeric_limits<float>::quiet_NaN();
  bad.accumulator_pressure_bar = -std::numeric_limits<float>::infinity();
  bad.engine_speed_rpm = 1700.0F;  // a finite change still passes

  for (int k = 0; k < 3; ++k) {
    const SensorInputs out = input_conditioning_step(st, bad);
    EXPECT_EQ(out.gear_position_mm, 20.0F);
    EXPECT_EQ(out.accumulator_pressure_bar, 40.0F);
    EXPECT_EQ(out.engine_speed_rpm, 1700.0F);
  }
  EXPECT_EQ(st.invalid_steps[0], 3U);  // gear position
  EXPECT_EQ(st.invalid_steps[6], 3U);  // accumulator pressure
  EXPECT_EQ(st.invalid_steps[3], 0U);  // engine speed
  EXPECT_EQ(st.invalid_total, 6U);

  // Recovery resets the consecutive counter, not the total.
  (void)input_conditioning_step(st, plausible());
  EXPECT_EQ(st.invalid_steps[0], 0U);
  EXPECT_EQ(st.invalid_total, 6U);
}

TEST(InputConditioning, NaNBeforeAnyGoodValueGivesTheInitValue) {
  InputConditioningState st{};
  input_conditioning_init(st);
  SensorInputs bad = plausible();
  bad.battery_voltage_V = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(input_conditioning_step(st, bad).battery_voltage_V, 12.0F);
}
