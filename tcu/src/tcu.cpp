#include "amtcal/tcu/tcu.hpp"

namespace amtcal {
namespace tcu {

void tcu_init(TcuState& state) {
  state.step_count = 0U;
  input_conditioning_init(state.inputs);
  state.conditioned = state.inputs.last_good;
}

TcuOutputs tcu_step(TcuState& state, const TcuCalibration& /*calibration*/, const TcuInputs& inputs) {
  if (state.step_count < 0xFFFFFFFFU) {
    ++state.step_count;
  }
  state.conditioned = input_conditioning_step(state.inputs, inputs.sensors);

  // No controller is wired in yet, so every actuator stays de-energized.
  return safe_outputs();
}

}  // namespace tcu
}  // namespace amtcal
