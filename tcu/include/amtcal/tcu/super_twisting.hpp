// Second-order sliding-mode control law: the super-twisting algorithm of thesis §3.2.1.
// The caller forms the sliding variable s (eq. 3.1, see sliding_variable()); this unit turns
// s into the control u. Two forms:
//  * bounded (eq. 3.5-3.7): u = u1 + u2, u1' = -u if |u| > 1 else -W sign(s),
//    u2 = -lambda |s|^rho sign(s) inside the boundary layer |s| <= s0, -lambda s0^rho sign(s)
//    outside; the output is finally saturated to [output_min, output_max] within [-1, 1]
//    (the actuator's normalized range) and the integral part stops at that range (anti-windup);
//  * simplified (eq. 3.9-3.10): u = u1 - lambda |s|^(1/2) sign(s), u1' = -W sign(s); s0 = inf,
//    rho = 1/2. Firmware still bounds the integrator at integrator_limit (anti-windup).
// W and lambda are given in per mille of the normalized output (W in permille/s, lambda in
// permille/(unit of s)^rho; with a 1 A current span that is mA/s and mA/(unit of s)^rho), so
// that their useful values are O(1..5000) and the GA's precision of 0.1 (Table 3.2) is
// meaningful; see docs/TCU_CONTROL.md.
#ifndef AMTCAL_TCU_SUPER_TWISTING_HPP
#define AMTCAL_TCU_SUPER_TWISTING_HPP

// struct SuperTwistingParams (W, lambda, rho, s0 in the unit of s, form), generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/super_twisting_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct SuperTwistingState {
  float u1;  ///< integral part
  float u;   ///< last unsaturated u1 + u2 (eq. 3.6 switches on |u|)
};

void super_twisting_init(SuperTwistingState& state);

/// One step with sliding variable s; W and lambda may differ from params (the fuzzy tuner
/// adapts them), so they come in explicitly. Returns u (bounded form: |u| <= 1).
float super_twisting_step(SuperTwistingState& state, const SuperTwistingParams& params, float w_pm_s, float lambda_pm,
                          float s);

/// Sliding variable of eq. 3.1: s = e' + c1 e + c2 e^3.
constexpr float sliding_variable(float e, float e_dot, float c1, float c2) {
  return e_dot + (c1 * e) + (c2 * e * e * e);
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SUPER_TWISTING_HPP
