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

struct ClutchControllerParams {
  SlidingModeParams smc;            ///< e in mm, s in mm/s
  RobustDifferentiatorParams diff;  ///< e -> e'
  float hold_current_A;             ///< flow-neutral valve current (travel held)
  float min_current_A;
  float max_current_A;
  float slip_kp_mm_rpm;  ///< slip PI: travel correction per 1/min of slip error
  float slip_ki_mm_rpm_s;
  float slip_correction_limit_mm;  ///< |correction| bound (anti-windup range)
  float max_travel_mm;             ///< travel targets are clamped to [0, max]
};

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
