// The TCU as one object with a fixed 1 ms step: TcuState holds everything that persists
// between steps (no global mutable state), TcuCalibration everything tunable (read only).
//
// One step (docs/ARCHITECTURE.md, "Inside the TCU step"): input conditioning -> shift
// management (CAN rx/E2E, monitors, DEM, fault reaction, strategy, CAN tx) -> shift
// feedback from the conditioned sensors -> gear-shift state machine -> launch -> actuator
// command (trajectory durations from the calibration maps) -> actuator control -> output
// checks.
#ifndef AMTCAL_TCU_TCU_HPP
#define AMTCAL_TCU_TCU_HPP

#include <cstdint>

#include "amtcal/tcu/actuator_calibration.hpp"
#include "amtcal/tcu/actuator_control.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/input_conditioning.hpp"
#include "amtcal/tcu/launch_control.hpp"
#include "amtcal/tcu/shift_management.hpp"
#include "amtcal/tcu/tcu_io.hpp"
#include "amtcal/tcu/trajectory_map.hpp"

namespace amtcal {
namespace tcu {

/// Gates of the selection cylinder (Table 2.1): 1/2, 3/4, 5, R.
enum class GateId : uint8_t { G12 = 0U, G34 = 1U, G5 = 2U, GR = 3U };
constexpr uint32_t kGateCount = 4U;

}  // namespace tcu
}  // namespace amtcal

// struct ShiftFeedbackParams (how the state machine's feedback, ShiftFeedback, is derived from the
// conditioned sensors) and constexpr default_shift_feedback_params(), generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/feedback_defaults.hpp"
#include "amtcal/tcu/schema/shift_feedback_params_struct.hpp"

// struct TcuCalibration: the tunable data the TCU reads but never writes, filled from generated
// constant tables on target and from calibration files in SiL; and constexpr
// set_default_tcu_scalars(TcuCalibration&), its own scalars and the compiled-in maps. Generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/tcu_calibration_struct.hpp"
#include "amtcal/tcu/schema/tcu_defaults.hpp"

namespace amtcal {
namespace tcu {

/// The defaults of every unit and the maps compiled into this build
/// (&kCompiledTrajectoryMaps == &compiled_trajectory_maps()). constexpr: a calibration built
/// from it can live in flash.
constexpr TcuCalibration default_calibration() {
  TcuCalibration c{};
  c.actuator = default_actuator_calibration();
  c.shift_management = default_shift_management_params();
  c.gear_shift = default_gear_shift_params();
  c.feedback = default_shift_feedback_params();
  c.launch = default_launch_params();
  set_default_tcu_scalars(c);
  return c;
}

struct TcuState {
  uint32_t step_count;  ///< steps since init, saturating (1 step = 1 ms)
  InputConditioningState inputs;
  SensorInputs conditioned;  ///< this step's sensors after conditioning (telemetry)
  ShiftManagementState shift_management;
  ShiftManagementOutputs shift_management_out;  ///< this step's (telemetry)
  GearShiftState gear_shift;
  GearShiftOutput gear_shift_out;  ///< this step's (telemetry)
  LaunchState launch;
  LaunchOutput launch_out;  ///< this step's (telemetry)
  ActuatorControlState actuator;
  ActuatorCommand actuator_command;    ///< this step's command (telemetry, tests)
  ShiftKind shift_kind;                ///< latched when the running shift started
  float shift_speed_rpm;               ///< n1 when the running shift started (map axis)
  float shift_torque_Nm;               ///< CAN engine torque then (map axis)
  TrajectoryDurations trajectory_ms;   ///< (t1, t2, t3) of the running shift
  bool trajectory_from_map;            ///< false: calibration default durations
  float reengage_slip_start_rpm;       ///< slip when the clutch started to re-engage
  uint16_t ms_torque_requested;        ///< since the intervention started, saturating
  float valve_command_A[kValveCount];  ///< last step's current set points (valve monitors)
  float engine_torque_request_Nm;      ///< last step's request (TCU_Status)
  bool torque_intervention_active;
};

void tcu_init(TcuState& state);

/// One 1 ms step. Never fails: any doubt ends in safe outputs.
TcuOutputs tcu_step(TcuState& state, const TcuCalibration& calibration, const TcuInputs& inputs);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_TCU_HPP
