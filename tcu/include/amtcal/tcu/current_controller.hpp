// Inner current loop of one valve coil (thesis Fig. 3.31-3.32): PI on the coil current with a
// 120 Hz dither on the reference, voltage feedforward of the coil (u = R i + L di/dt),
// battery-voltage compensation (duty = voltage / U_batt) and a signed H-bridge duty in
// [-1, 1]; negative duty = reverse voltage, which discharges the coil quickly.
//   i_ref = clamp(i_target, 0, i_max) + A_d sin(2 pi f_d t)   (dither only while i_target > 0)
//   u_V   = R_ff i_ref + L_ff (i_ref - i_ref,prev)/Ts + PI(i_ref - i_meas)   PI bounded to +-U_batt
//   duty  = clamp(u_V / max(U_batt, U_min), -1, 1)
#ifndef AMTCAL_TCU_CURRENT_CONTROLLER_HPP
#define AMTCAL_TCU_CURRENT_CONTROLLER_HPP

#include "amtcal/tcu/pi_controller.hpp"

// struct CurrentControllerParams, generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/current_controller_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct CurrentControllerState {
  PiState pi;
  float dither_phase_rad;  ///< in [0, 2 pi)
  float last_reference_A;  ///< i_ref of the previous step (for the L di/dt feedforward)
};

struct CurrentControllerOutput {
  float duty;         ///< H-bridge duty, [-1, 1]
  float reference_A;  ///< i_ref including dither (telemetry)
};

void current_controller_init(CurrentControllerState& state);

CurrentControllerOutput current_controller_step(CurrentControllerState& state, const CurrentControllerParams& params,
                                                float target_A, float measured_A, float battery_V);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CURRENT_CONTROLLER_HPP
