#include "amtcal/tcu/tcu.hpp"

namespace amtcal {
namespace tcu {

TcuCalibration default_calibration() {
  TcuCalibration c{};
  c.actuator = default_actuator_calibration();
  c.shift_management = default_shift_management_params();
  c.gear_shift = default_gear_shift_params();
  c.feedback = default_shift_feedback_params();
  c.launch = default_launch_params();
  c.reengage_slip_ramp_ms = 300U;
  c.trajectory_maps = &compiled_trajectory_maps();
  return c;
}

void tcu_init(TcuState& state) {
  state = TcuState{};
  state.step_count = 0U;
  input_conditioning_init(state.inputs);
  state.conditioned = state.inputs.last_good;
}

TcuOutputs tcu_step(TcuState& state, const TcuCalibration& /*calibration*/, const TcuInputs& inputs) {
  if (state.step_count < 0xFFFFFFFFU) {
    ++state.step_count;
  }
  state.conditioned = input_conditioning_step(state.inputs, inputs.sensors);
  // Interface only in this commit: the units are wired in the next one.
  return safe_outputs();
}

}  // namespace tcu
}  // namespace amtcal
