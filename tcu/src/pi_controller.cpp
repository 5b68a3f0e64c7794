#include "amtcal/tcu/pi_controller.hpp"

#include "amtcal/tcu/scalar.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

void pi_init(PiState& state) { state.integral = 0.0F; }

float pi_step(PiState& state, const PiParams& params, float e, float feedforward) {
  const float e_f = finite_or(e, 0.0F);
  const float ff = finite_or(feedforward, 0.0F);
  const float candidate = clamp(state.integral + (params.ki * e_f * kStepTime_s), params.out_min, params.out_max);
  const float u_unsat = (params.kp * e_f) + candidate + ff;
  const bool saturated_high = (u_unsat > params.out_max) && (e_f > 0.0F);
  const bool saturated_low = (u_unsat < params.out_min) && (e_f < 0.0F);
  if (!saturated_high && !saturated_low) {
    state.integral = candidate;  // conditional integration (anti-windup)
  }
  state.integral = finite_or(state.integral, 0.0F);
  const float u = (params.kp * e_f) + state.integral + ff;
  return clamp(finite_or(u, 0.0F), params.out_min, params.out_max);
}

}  // namespace tcu
}  // namespace amtcal
