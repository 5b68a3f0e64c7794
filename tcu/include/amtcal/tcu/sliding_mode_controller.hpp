// One second-order sliding-mode controller as the ASMC and the clutch use it (thesis §3.2.1):
// sliding variable s = e' + c1 e + c2 e^3 (eq. 3.1) from the error e and its derivative e'
// (from the robust exact differentiator, eq. 3.11-3.14, run by the owner so that several
// controllers on one error share it), super-twisting law (eq. 3.5-3.10) and the scaling of
// the normalized control to a current, i = u * current_span_A.
#ifndef AMTCAL_TCU_SLIDING_MODE_CONTROLLER_HPP
#define AMTCAL_TCU_SLIDING_MODE_CONTROLLER_HPP

#include "amtcal/tcu/super_twisting.hpp"

// struct SlidingModeParams (c2 in 1/([unit of e]^2 s)), generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/sliding_mode_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct SlidingModeState {
  SuperTwistingState law;
  float s;  ///< last sliding variable (telemetry, fuzzy input)
};

void sliding_mode_init(SlidingModeState& state);

/// eq. 3.1 for this controller's c1, c2.
constexpr float sliding_mode_surface(const SlidingModeParams& params, float e, float e_dot) {
  return sliding_variable(e, e_dot, params.c1_per_s, params.c2);
}

/// Law on a given s with explicit gains (the FSMPC's fuzzy-adapted W, lambda); returns the
/// current command in A (signed).
float sliding_mode_step_gains(SlidingModeState& state, const SlidingModeParams& params, float s, float w_pm_s,
                              float lambda_pm);

/// Law with the base gains of params; returns the signed current command in A.
float sliding_mode_step(SlidingModeState& state, const SlidingModeParams& params, float e, float e_dot);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SLIDING_MODE_CONTROLLER_HPP
