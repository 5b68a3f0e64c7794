// Synchronizer adaptive sliding-mode controller (ASMC, thesis Fig. 3.6 and 3.8):
//  * FSMPC: fuzzy sliding-mode position control on the main valve of the gear being engaged
//    (Table 2.1); super-twisting on s = e' + c1 e + c2 e^3 with e = d (s_actual - s_target)
//    (eq. 3.1-3.2 in the gear's frame, d = direction the main valve pushes); the fuzzy tuner
//    adds dW, dlambda (from s and s') to the calibrated base W, lambda each step;
//  * SMPC: sliding-mode position correction on the opposite valve, active only while
//    |e| > s_trigger; its command reaches the valve through the -1 gain of Fig. 3.6 (its
//    super-twisting integrator restarts from 0 at each activation);
//  * SMSC: sliding-mode speed-difference control while the synchronizer locks (phase t2, until
//    |delta omega| first falls below the trajectory's synchronized_speed_rad_s),
//    e = -sigma (delta_omega_actual - delta_omega_target) (eq. 3.3, sigma = sign of delta
//    omega when locking began, so e > 0 means "ahead of the ramp"), added to the main valve;
//  * output stage: each valve command clipped to [0, inf), plus i0, limited (sync_valves).
// Each part can be switched off (GA stages, ablation of Table 3.6); switched off = output 0.
#ifndef AMTCAL_TCU_ASMC_HPP
#define AMTCAL_TCU_ASMC_HPP

#include "amtcal/tcu/fuzzy_tuner.hpp"
#include "amtcal/tcu/robust_differentiator.hpp"
#include "amtcal/tcu/sliding_mode_controller.hpp"
#include "amtcal/tcu/sync_valves.hpp"

// struct AsmcParams (FSMPC: e in mm, s in mm/s; SMPC: e in mm; SMSC: e in rad/s, s in rad/s^2),
// generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/asmc_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct AsmcInputs {
  float position_mm;              ///< s_syn,actual (sensor frame)
  float position_target_mm;       ///< s_syn,target (trajectory)
  float speed_diff_rad_s;         ///< delta omega actual (eq. 3.4)
  float speed_diff_target_rad_s;  ///< delta omega target (Fig. 3.7)
  bool locking;                   ///< synchronizer locking phase (t2): SMSC active
  ValveChannel main_valve;        ///< valve of the gear being engaged (Table 2.1)
  float main_direction;           ///< +1/-1: position change when the main valve pushes
  /// |delta omega| below which the synchronizer counts as synchronized in phase t2 (the
  /// trajectory's threshold, which also ends the phase): the SMSC's force is then taken off.
  /// Kept on, the SMSC pushes the sleeve through the released ring to the gear's dogs on the
  /// "second bump" of delta omega (seen: 2.5 A, the sleeve 2 mm ahead of the held reference).
  float synchronized_speed_rad_s;
};

struct AsmcState {
  RobustDifferentiatorState position_diff;
  RobustDifferentiatorState surface_diff;
  RobustDifferentiatorState speed_diff;
  SlidingModeState fsmpc;
  SlidingModeState smpc;
  SlidingModeState smsc;
  bool smpc_active;
  bool locking_active;
  bool synchronized;  ///< |delta omega| fell below synchronized_speed_rad_s in this phase t2
  float speed_sign;   ///< sigma
  float w_pm_s;       ///< W used this step (telemetry)
  float lambda_pm;    ///< lambda used this step
};

struct AsmcOutput {
  SyncValveCurrents currents;  ///< current targets of the inner loops
  float fsmpc_A;               ///< FSMPC command before the valve stage
  float smpc_A;                ///< SMPC command after the -1 gain
  float smsc_A;                ///< SMSC command
};

void asmc_init(AsmcState& state);

AsmcOutput asmc_step(AsmcState& state, const AsmcParams& params, const AsmcInputs& in);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_ASMC_HPP
