// The actuator functions of one TCU step (Fig. 1.5, Fig. 3.31): the synchronizer trajectory,
// the synchronizer position controller (ASMC, or the PI baseline), the clutch position
// controller and the three inner current loops with dither, ending in signed H-bridge
// duties. The gear-shift state machine fills ActuatorCommand each step.
#ifndef AMTCAL_TCU_ACTUATOR_CONTROL_HPP
#define AMTCAL_TCU_ACTUATOR_CONTROL_HPP

#include <cstdint>

#include "amtcal/tcu/actuator_calibration.hpp"
#include "amtcal/tcu/tcu_io.hpp"
#include "amtcal/tcu/trajectory_map.hpp"

namespace amtcal {
namespace tcu {

/// What the synchronizer actuator does this step.
enum class SyncMode : uint8_t {
  Off = 0U,    ///< both PCVs de-energized (current targets 0)
  Shift = 1U,  ///< follow the (t1, t2, t3) trajectory into target_gear; starts on entry
               ///< (target_gear Neutral = Hold at the calibrated neutral position)
  Hold = 2U,   ///< hold hold_position_mm (e.g. neutral) with the valve pushing towards it
};

struct ActuatorCommand {
  SyncMode sync_mode;
  Gear target_gear;        ///< gear to engage in Shift mode (selects valve and direction)
  float hold_position_mm;  ///< Hold mode target
  ClutchMode clutch_mode;
  float clutch_target_mm;  ///< Position: travel target; Slip: feedforward travel
  float clutch_slip_target_rpm;
  /// Shift mode: (t1, t2, t3) of this shift, resolved by shift_trajectory_durations (the map
  /// cell, or the calibration's defaults when no map covers the shift); unused otherwise.
  TrajectoryDurations trajectory_ms;
};

struct ActuatorMeasurements {
  float gear_position_mm;
  float clutch_position_mm;
  float speed_diff_rad_s;  ///< synchronizer speed difference, eq. 3.4 (computed by the caller)
  float clutch_slip_rpm;   ///< n_e - n1
  float pcv1_current_A;
  float pcv2_current_A;
  float clutch_valve_current_A;
  float battery_voltage_V;
};

struct ActuatorControlState {
  TrajectoryState trajectory;
  AsmcState asmc;
  SyncPiState sync_pi;
  ClutchControllerState clutch;
  CurrentControllerState pcv1_loop;
  CurrentControllerState pcv2_loop;
  CurrentControllerState clutch_loop;
  SyncMode last_sync_mode;
  ValveChannel hold_valve;    ///< valve pushing towards the hold target (latched on entry)
  TrajectoryPoint reference;  ///< this step's synchronizer reference (telemetry)
};

struct ActuatorControlOutput {
  float pcv1_duty;
  float pcv2_duty;
  float clutch_valve_duty;
  float pcv1_current_target_A;
  float pcv2_current_target_A;
  float clutch_valve_current_target_A;
  TrajectoryPhase phase;
  float position_target_mm;
};

void actuator_control_init(ActuatorControlState& state);

/// One 1 ms step. Every output is finite; duties are in [-1, 1].
ActuatorControlOutput actuator_control_step(ActuatorControlState& state, const ActuatorCalibration& cal,
                                            const ActuatorCommand& cmd, const ActuatorMeasurements& meas);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_ACTUATOR_CONTROL_HPP
