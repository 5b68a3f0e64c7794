// First basic function of every step: no NaN or inf measured value reaches a controller.
// A non-finite sensor value is replaced by the last finite one and counted; the counter
// is what diagnostics debounces into a DTC.
#ifndef AMTCAL_TCU_INPUT_CONDITIONING_HPP
#define AMTCAL_TCU_INPUT_CONDITIONING_HPP

#include <cstdint>

#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

/// Number of float channels in SensorInputs, in declaration order.
constexpr uint32_t kSensorChannelCount = 12U;

struct InputConditioningState {
  SensorInputs last_good;                       ///< last finite value per channel
  uint16_t invalid_steps[kSensorChannelCount];  ///< consecutive non-finite steps, saturating
  uint32_t invalid_total;                       ///< all replacements since init, saturating
};

/// Starts from a plausible standstill (engine off, pressure 0, battery 12 V).
void input_conditioning_init(InputConditioningState& state);

/// Returns the conditioned copy of raw; raw itself is never modified.
SensorInputs input_conditioning_step(InputConditioningState& state, const SensorInputs& raw);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_INPUT_CONDITIONING_HPP
