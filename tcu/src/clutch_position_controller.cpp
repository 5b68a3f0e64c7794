#include "amtcal/tcu/clutch_position_controller.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

void clutch_controller_init(ClutchControllerState& state) {
  robust_differentiator_init(state.diff);
  sliding_mode_init(state.smc);
  pi_init(state.slip_pi);
  state.reference_mm = 0.0F;
}

float clutch_controller_step(ClutchControllerState& state, const ClutchControllerParams& params,
                             const ClutchInputs& in) {
  if (in.mode == ClutchMode::Off) {
    clutch_controller_init(state);
    return 0.0F;
  }
  float reference = finite_or(in.target_mm, 0.0F);
  if (in.mode == ClutchMode::Slip) {
    const PiParams pi{params.slip_kp_mm_rpm, params.slip_ki_mm_rpm_s, -params.slip_correction_limit_mm,
                      params.slip_correction_limit_mm};
    reference += pi_step(state.slip_pi, pi, finite_or(in.slip_target_rpm - in.slip_rpm, 0.0F), 0.0F);
  } else {
    pi_init(state.slip_pi);
  }
  reference = clamp(reference, 0.0F, params.max_travel_mm);
  state.reference_mm = reference;
  const float e = finite_or(in.position_mm - reference, 0.0F);
  const float e_dot = robust_differentiator_step(state.diff, params.diff, e);
  const float command_A = sliding_mode_step(state.smc, params.smc, e, e_dot);
  return clamp(params.hold_current_A + command_A, params.min_current_A, params.max_current_A);
}

}  // namespace tcu
}  // namespace amtcal
