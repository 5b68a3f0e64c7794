#include "amtcal/tcu/asmc.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

void asmc_init(AsmcState& state) {
  robust_differentiator_init(state.position_diff);
  robust_differentiator_init(state.surface_diff);
  robust_differentiator_init(state.speed_diff);
  sliding_mode_init(state.fsmpc);
  sliding_mode_init(state.smpc);
  sliding_mode_init(state.smsc);
  state.smpc_active = false;
  state.locking_active = false;
  state.synchronized = false;
  state.speed_sign = 1.0F;
  state.w_pm_s = 0.0F;
  state.lambda_pm = 0.0F;
}

AsmcOutput asmc_step(AsmcState& state, const AsmcParams& params, const AsmcInputs& in) {
  const float d = (in.main_direction < 0.0F) ? -1.0F : 1.0F;
  // Phase t2 with the SMSC: the ring blocks the sleeve (FSMPC held, no pull-back on the ring's
  // deflection); the SMSC itself acts only until the synchronizer is synchronized.
  const bool locking = params.smsc_enabled && in.locking;
  const float speed_diff_rad_s = finite_or(in.speed_diff_rad_s, 0.0F);
  if (!locking) {
    state.synchronized = false;
  } else if (abs_f(speed_diff_rad_s) < finite_or(in.synchronized_speed_rad_s, 0.0F)) {
    state.synchronized = true;
  }
  const bool smsc_on = locking && !state.synchronized;
  // eq. 3.2 in the gear's frame: e > 0 = the sleeve is ahead of the reference.
  const float e = finite_or(d * (in.position_mm - in.position_target_mm), 0.0F);
  const float e_dot = robust_differentiator_step(state.position_diff, params.position_diff, e);
  // While the ring blocks, a sleeve beyond the sync position is compressing the ring's toothing,
  // not running ahead: the FSMPC does not pull it back (that lifts it off the ring). The SMPC
  // still sees the whole error, and acts beyond its trigger.
  const bool ring_deflection = locking && (e > 0.0F);
  const float e_fsmpc = ring_deflection ? 0.0F : e;
  const float e_dot_fsmpc = ring_deflection ? 0.0F : e_dot;

  // FSMPC (Fig. 3.8): s, fuzzy adaptation of W and lambda on (s, s'), super-twisting.
  const float s = sliding_mode_surface(params.fsmpc, e_fsmpc, e_dot_fsmpc);
  float w = params.fsmpc.law.w_pm_s;
  float lambda = params.fsmpc.law.lambda_pm;
  if (params.fuzzy_enabled) {
    const float s_dot = robust_differentiator_step(state.surface_diff, params.surface_diff, s);
    const FuzzyTunerOutput delta = fuzzy_tuner_step(params.fuzzy, s, s_dot);
    w = clamp(w + delta.dw_pm_s, 0.0F, params.w_max_pm_s);
    lambda = clamp(lambda + delta.dlambda_pm, 0.0F, params.lambda_max_pm);
  } else {
    robust_differentiator_init(state.surface_diff);
  }
  state.w_pm_s = w;
  state.lambda_pm = lambda;
  // While the SMSC regulates the locking force the ring blocks the sleeve, so the position
  // error says nothing about the force needed: the FSMPC's integral part is held (W = 0),
  // otherwise it winds up against the ring and throws the sleeve forward when the ring
  // releases it.
  const float fsmpc_A = sliding_mode_step_gains(state.fsmpc, params.fsmpc, s, locking ? 0.0F : w, lambda);

  // SMPC: only while |e| > s_trigger, through the -1 gain onto the opposite valve.
  float smpc_A = 0.0F;
  state.smpc_active = params.smpc_enabled && (abs_f(e) > params.smpc_trigger_mm);
  if (state.smpc_active) {
    smpc_A = -sliding_mode_step(state.smpc, params.smpc, e, e_dot);
  } else {
    sliding_mode_init(state.smpc);
  }

  // SMSC: speed-difference ramp during locking, added to the main valve.
  float smsc_A = 0.0F;
  if (smsc_on) {
    if (!state.locking_active) {
      state.speed_sign = (speed_diff_rad_s < 0.0F) ? -1.0F : 1.0F;
    }
    const float e_w = finite_or(-state.speed_sign * (in.speed_diff_rad_s - in.speed_diff_target_rad_s), 0.0F);
    const float e_w_dot = robust_differentiator_step(state.speed_diff, params.speed_diff, e_w);
    smsc_A = sliding_mode_step(state.smsc, params.smsc, e_w, e_w_dot);
  } else {
    robust_differentiator_init(state.speed_diff);
    sliding_mode_init(state.smsc);
  }
  state.locking_active = locking;

  // While the ring blocks and the speeds still differ, the main valve presses with at least
  // locking_min_current_A above i0. A synchronization running ahead of its ramp makes the SMSC
  // (which can only add) and the held FSMPC ask for less force than the detent and the ring's
  // toothing spring-back leave; the sleeve then lifts off, the cone runs free and the sleeve hits
  // the ring again (without this floor: 2-3 locks per shift on the vehicle's upshifts).
  float main_A = fsmpc_A + smsc_A;
  if (smsc_on && (main_A < params.locking_min_current_A)) {
    main_A = params.locking_min_current_A;
  }
  AsmcOutput out{};
  out.currents = compose_valve_currents(params.valves, in.main_valve, main_A, smpc_A);
  out.fsmpc_A = fsmpc_A;
  out.smpc_A = smpc_A;
  out.smsc_A = smsc_A;
  return out;
}

}  // namespace tcu
}  // namespace amtcal
