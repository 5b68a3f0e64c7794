// Clutch release-travel controller (thesis §3 intro: "its working mechanism and operating
// basics are similar"; App. A.10 / Fig. A.9): the same sliding-mode blocks as the FSMPC
// without fuzzy part, on e = x_actual - x_target (mm, 0 = closed), driving the clutch
// proportional valve around its flow-neutral current:
//   i = clamp(i_hold + u * span, i_min, i_max), u from super-twisting on eq. 3.1.
// Modes: Off (valve de-energized, target 0 A), Position (opening/closing: follow a travel
// target) and Slip (launch: the travel target is the feedforward travel plus a PI correction
// on the slip-speed error, more slip wanted -> more release travel).
#ifndef AMTCAL_TCU_CLUTCH_POSITION_CONTROLLER_HPP
#define AMTCAL_TCU_CLUTCH_POSITION_CONTROLLER_HPP

#include <cstdint>

#include "amtcal/tcu/pi_controller.hpp"
#include "amtcal/tcu/robust_differentiator.hpp"
#include "amtcal/tcu/sliding_mode_controller.hpp"

namespace amtcal {
namespace tcu {

enum class ClutchMode : uint8_t { Off = 0U, Position = 1U, Slip = 2U };

}  // namespace tcu
}  // namespace amtcal

// struct ClutchControllerParams (SMC: e in mm, s in mm/s), generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/clutch_controller_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct ClutchInputs {
  ClutchMode mode;
  float position_mm;      ///< measured release travel
  float target_mm;        ///< Position: travel target; Slip: feedforward travel
  float slip_rpm;         ///< measured slip n_e - n1 (Slip mode)
  float slip_target_rpm;  ///< wanted slip (Slip mode)
};

struct ClutchControllerState {
  RobustDifferentiatorState diff;
  SlidingModeState smc;
  PiState slip_pi;
  float reference_mm;  ///< travel reference actually tracked (telemetry)
};

void clutch_controller_init(ClutchControllerState& state);

/// Returns the clutch valve current target (A).
float clutch_controller_step(ClutchControllerState& state, const ClutchControllerParams& params,
                             const ClutchInputs& in);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CLUTCH_POSITION_CONTROLLER_HPP
