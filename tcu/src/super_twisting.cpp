#include "amtcal/tcu/super_twisting.hpp"

#include <cmath>

#include "amtcal/tcu/scalar.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr float kPerMille = 0.001F;

/// |x|^rho for x >= 0, rho in (0, 0.5]; the common rho = 0.5 takes the cheap square root.
float power_rho(float x, float rho) {
  if (x <= 0.0F) {
    return 0.0F;
  }
  if (rho == 0.5F) {
    return std::sqrt(x);
  }
  return std::pow(x, rho);
}

}  // namespace

void super_twisting_init(SuperTwistingState& state) {
  state.u1 = 0.0F;
  state.u = 0.0F;
}

float super_twisting_step(SuperTwistingState& state, const SuperTwistingParams& params, float w_pm_s, float lambda_pm,
                          float s) {
  const float w = finite_or(w_pm_s, 0.0F) * kPerMille;
  const float lambda = finite_or(lambda_pm, 0.0F) * kPerMille;
  const float s_f = finite_or(s, 0.0F);
  const float sgn = sign_f(s_f);
  float u_raw = 0.0F;
  float u_out = 0.0F;
  if (params.bounded) {
    // eq. 3.6: the integral part pulls u back once |u| exceeds 1, else it twists with -W sign(s).
    // The switch looks at the unsaturated u of the previous step.
    const float u1_dot = (abs_f(state.u) > 1.0F) ? -state.u : (-w * sgn);
    // eq. 3.7: root term, frozen at its boundary value outside |s| <= s0.
    const float s_abs = (abs_f(s_f) > params.boundary_layer) ? params.boundary_layer : abs_f(s_f);
    const float u2 = -lambda * power_rho(s_abs, params.rho) * sgn;
    // Anti-windup at the output range [output_min, output_max] (a one-sided valve stage clips
    // at 0): the integral part does not run further into a limit the output already sits at.
    const float u1_next = state.u1 + (u1_dot * kStepTime_s);
    const bool wind_up = (((u1_next + u2) > params.output_max) && (u1_dot > 0.0F)) ||
                         (((u1_next + u2) < params.output_min) && (u1_dot < 0.0F));
    if (!wind_up) {
      state.u1 = u1_next;
    }
    u_raw = state.u1 + u2;
    u_out = clamp(u_raw, params.output_min, params.output_max);
  } else {
    // eq. 3.10 (Euler, 1 ms) and eq. 3.9 with rho = 1/2.
    state.u1 = clamp(state.u1 - (w * sgn * kStepTime_s), -params.integrator_limit, params.integrator_limit);
    u_raw = state.u1 - (lambda * power_rho(abs_f(s_f), 0.5F) * sgn);
    u_out = u_raw;
  }
  state.u = finite_or(u_raw, 0.0F);
  state.u1 = finite_or(state.u1, 0.0F);
  return finite_or(u_out, 0.0F);
}

}  // namespace tcu
}  // namespace amtcal
