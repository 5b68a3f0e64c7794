#include "amtcal/tcu/robust_differentiator.hpp"

#include <cmath>

#include "amtcal/tcu/scalar.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

void robust_differentiator_init(RobustDifferentiatorState& state) {
  state.e_tilde = 0.0F;
  state.nu = 0.0F;
  state.started = false;
}

float robust_differentiator_step(RobustDifferentiatorState& state, const RobustDifferentiatorParams& params, float e) {
  if (!is_finite(e)) {
    return state.nu;  // hold the estimate; the sample carries no information
  }
  if (!state.started) {
    state.e_tilde = e;
    state.nu = 0.0F;
    state.started = true;
    return 0.0F;
  }
  const float eps = state.e_tilde - e;                                                  // eq. 3.12
  const float e_hat = state.nu - (params.theta * std::sqrt(abs_f(eps)) * sign_f(eps));  // eq. 3.13
  state.nu -= params.psi * sign_f(eps) * kStepTime_s;                                   // eq. 3.14
  state.e_tilde += e_hat * kStepTime_s;                                                 // eq. 3.11
  if (!is_finite(state.nu) || !is_finite(state.e_tilde)) {
    state.e_tilde = e;
    state.nu = 0.0F;
    return 0.0F;
  }
  return e_hat;
}

}  // namespace tcu
}  // namespace amtcal
