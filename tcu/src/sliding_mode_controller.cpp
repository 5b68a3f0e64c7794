#include "amtcal/tcu/sliding_mode_controller.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

void sliding_mode_init(SlidingModeState& state) {
  super_twisting_init(state.law);
  state.s = 0.0F;
}

float sliding_mode_step_gains(SlidingModeState& state, const SlidingModeParams& params, float s, float w_pm_s,
                              float lambda_pm) {
  state.s = finite_or(s, 0.0F);
  const float u = super_twisting_step(state.law, params.law, w_pm_s, lambda_pm, state.s);
  return finite_or(u * params.current_span_A, 0.0F);
}

float sliding_mode_step(SlidingModeState& state, const SlidingModeParams& params, float e, float e_dot) {
  return sliding_mode_step_gains(state, params, sliding_mode_surface(params, e, e_dot), params.law.w_pm_s,
                                 params.law.lambda_pm);
}

}  // namespace tcu
}  // namespace amtcal
