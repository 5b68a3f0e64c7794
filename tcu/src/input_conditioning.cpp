#include "amtcal/tcu/input_conditioning.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

// The channels as an array of member pointers, so one bounded loop handles all of them.
using Channel = float SensorInputs::*;
constexpr Channel kChannels[kSensorChannelCount] = {
    &SensorInputs::gear_position_mm,         &SensorInputs::gate_position_mm,
    &SensorInputs::clutch_position_mm,       &SensorInputs::engine_speed_rpm,
    &SensorInputs::input_shaft_speed_rpm,    &SensorInputs::output_shaft_speed_rpm,
    &SensorInputs::accumulator_pressure_bar, &SensorInputs::pcv1_current_A,
    &SensorInputs::pcv2_current_A,           &SensorInputs::clutch_valve_current_A,
    &SensorInputs::battery_voltage_V,        &SensorInputs::longitudinal_accel_m_s2,
};

constexpr uint16_t kCounterMax = 0xFFFFU;
constexpr uint32_t kTotalMax = 0xFFFFFFFFU;

}  // namespace

void input_conditioning_init(InputConditioningState& state) {
  state.last_good = SensorInputs{0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 12.0F, 0.0F};
  for (uint32_t i = 0U; i < kSensorChannelCount; ++i) {
    state.invalid_steps[i] = 0U;
  }
  state.invalid_total = 0U;
}

SensorInputs input_conditioning_step(InputConditioningState& state, const SensorInputs& raw) {
  SensorInputs out = raw;
  for (uint32_t i = 0U; i < kSensorChannelCount; ++i) {
    const Channel ch = kChannels[i];
    if (is_finite(raw.*ch)) {
      state.last_good.*ch = raw.*ch;
      state.invalid_steps[i] = 0U;
    } else {
      out.*ch = state.last_good.*ch;
      if (state.invalid_steps[i] < kCounterMax) {
        ++state.invalid_steps[i];
      }
      if (state.invalid_total < kTotalMax) {
        ++state.invalid_total;
      }
    }
  }
  return out;
}

}  // namespace tcu
}  // namespace amtcal
