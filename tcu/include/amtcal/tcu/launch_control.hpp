// Launch and creep (thesis Fig. 1.5 "driving functions"): at standstill in
// 1st or R the gear is engaged but the clutch is not simply closed. The unit owns the
// clutch while the car is slower than launch_max_speed_kmh in a launch gear and the shift
// state machine is not moving the sleeve:
//
//   phase   | entered when                                   | clutch
//   Stop    | brake pressed, pedal below pedal_launch_pct    | open (clutch_open_mm)
//   Creep   | brake released, pedal below pedal_launch_pct   | slip control: n1 towards creep_input_speed_rpm
//   Launch  | pedal at or above pedal_launch_pct              | slip control: n_e held at the launch engine speed of
//   the pedal Closed  | slip below lockup_slip_rpm for lockup_ms        | closed (normal driving; re-armed at
//   standstill)
//
// Slip control "against engine speed": the slip target is n_e,target - n1 (Launch) or
// n_e - n1,creep (Creep); the clutch controller's Slip mode (clutch_position_controller)
// corrects the travel around the kiss-point feedforward until the measured slip n_e - n1
// follows it. As n1 rises the target slip falls to zero and the clutch locks up.
#ifndef AMTCAL_TCU_LAUNCH_CONTROL_HPP
#define AMTCAL_TCU_LAUNCH_CONTROL_HPP

#include <cstdint>

#include "amtcal/tcu/clutch_position_controller.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

enum class LaunchPhase : uint8_t { Inactive = 0U, Stop = 1U, Creep = 2U, Launch = 3U, Closed = 4U };

constexpr uint32_t kLaunchPedalPoints = 4U;

}  // namespace tcu
}  // namespace amtcal

// struct LaunchParams and constexpr default_launch_params(), generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/launch_defaults.hpp"
#include "amtcal/tcu/schema/launch_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct LaunchInputs {
  bool enabled;  ///< engaged gear is 1st or R and the state machine lets the clutch go
  float vehicle_speed_kmh;
  float accelerator_pedal_pct;
  bool brake_pressed;
  float engine_speed_rpm;       ///< n_e
  float input_shaft_speed_rpm;  ///< n1
};

struct LaunchOutput {
  bool active;  ///< the launch unit commands the clutch this step
  LaunchPhase phase;
  ClutchMode clutch_mode;
  float clutch_target_mm;        ///< Position target, or Slip feedforward
  float clutch_slip_target_rpm;  ///< n_e - n1 wanted (Slip)
};

struct LaunchState {
  LaunchPhase phase;
  uint16_t locked_ms;
};

void launch_init(LaunchState& state);

LaunchOutput launch_step(LaunchState& state, const LaunchParams& params, const LaunchInputs& in);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_LAUNCH_CONTROL_HPP
