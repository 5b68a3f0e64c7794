// PI controller with anti-windup, the thesis's baseline (Table 3.7, Fig. 3.10 left) and the
// core of the inner current loop (Fig. 3.31). u = kp e + I, I' = ki e (Euler, 1 ms), output
// saturated to [out_min, out_max]. Anti-windup by conditional integration: the integrator
// stops while the output is saturated and the error would drive it further into saturation,
// and it never leaves [out_min, out_max] itself.
#ifndef AMTCAL_TCU_PI_CONTROLLER_HPP
#define AMTCAL_TCU_PI_CONTROLLER_HPP

namespace amtcal {
namespace tcu {

struct PiParams {
  float kp;       ///< proportional gain, [unit of u]/[unit of e]
  float ki;       ///< integral gain, [unit of u]/([unit of e] s)
  float out_min;  ///< lower output bound
  float out_max;  ///< upper output bound
};

struct PiState {
  float integral;  ///< I, [unit of u]
};

void pi_init(PiState& state);

/// One step with error e (= reference - measurement, positive drives u up); feedforward is
/// added before saturation and counts for the anti-windup decision. Returns the saturated u.
float pi_step(PiState& state, const PiParams& params, float e, float feedforward);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_PI_CONTROLLER_HPP
