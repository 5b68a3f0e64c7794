// The TCU's side of the TCU/plant boundary: what the firmware reads every 1 ms step and
// what it drives. Plain data, fixed-width types, units in every name. The TCU never sees a
// plant type; the SiL coupling (calib/) and the CAN nodes (bus/) fill these structs.
#ifndef AMTCAL_TCU_TCU_IO_HPP
#define AMTCAL_TCU_TCU_IO_HPP

#include <cstdint>

#include "amtcal/tcu/can_frame.hpp"

namespace amtcal {
namespace tcu {

/// Fixed TCU step: every controller, filter and counter assumes it.
constexpr float kStepTime_s = 0.001F;
constexpr uint32_t kStepTime_us = 1000U;

/// Hard-wired sensors, already converted to physical units by the I/O layer
/// (ADC counts and frequency inputs are a board-support concern, outside tcu/).
struct SensorInputs {
  float gear_position_mm;          ///< shift rod / synchronizer sleeve position, sensor frame (neutral ~20 mm)
  float gate_position_mm;          ///< gate-selection cylinder position, sensor frame
  float clutch_position_mm;        ///< clutch release travel, 0 = closed (engaged)
  float engine_speed_rpm;          ///< n_e, crankshaft
  float input_shaft_speed_rpm;     ///< n1, transmission input (main) shaft
  float output_shaft_speed_rpm;    ///< n2, transmission output (secondary) shaft
  float accumulator_pressure_bar;  ///< hydraulic supply pressure
  float pcv1_current_A;            ///< measured coil current, pressure control valve 1
  float pcv2_current_A;            ///< measured coil current, pressure control valve 2
  float clutch_valve_current_A;    ///< measured coil current, clutch proportional valve
  float battery_voltage_V;         ///< supply of the H-bridges
  float longitudinal_accel_m_s2;   ///< vehicle longitudinal acceleration (TCU-mounted sensor)
};

/// Signals received from the vehicle CAN bus (engine ECU, brake ECU, cluster), unpacked by
/// the TCU's own CAN reception (can_rx) from the frames in TcuInputs. A message that timed
/// out or failed its E2E check has its valid flag cleared; the values then hold the last
/// good ones.
struct CanInputs {
  float engine_speed_rpm;       ///< engine ECU's own speed signal
  float engine_torque_Nm;       ///< actual indicated engine torque
  float accelerator_pedal_pct;  ///< 0 = released, 100 = full load
  float wheel_speed_front_left_rpm;
  float wheel_speed_front_right_rpm;
  float wheel_speed_rear_left_rpm;
  float wheel_speed_rear_right_rpm;
  bool brake_pressed;
  bool engine_message_valid;  ///< engine speed/torque message OK (E2E and timeout)
  bool pedal_message_valid;   ///< accelerator message OK
  bool brake_message_valid;   ///< brake/wheel speed message OK
};

/// Selector lever position (the driver's gear-range choice).
enum class SelectorLever : uint8_t { Park = 0U, Reverse = 1U, Neutral = 2U, Drive = 3U, Manual = 4U };

/// Driving mode switch: selects the comfort/middle/sport calibration maps.
enum class DrivingMode : uint8_t { Comfort = 0U, Middle = 1U, Sport = 2U };
constexpr uint32_t kDrivingModeCount = 3U;  ///< comfort, middle, sport (DrivingMode order)

struct DriverInputs {
  SelectorLever lever;
  DrivingMode mode;
  bool tip_up;    ///< manual upshift request (edge is detected inside the TCU)
  bool tip_down;  ///< manual downshift request
};

/// Most CAN frames the TCU takes in one step; further frames of the same step are ignored
/// (at the DBC cycle times at most kCanRxMessageCount frames arrive per millisecond).
constexpr uint32_t kTcuMaxRxFramesPerStep = 8U;

/// Everything the TCU reads in one step. The bus is the only source of the CAN signals:
/// the frames received since the last step go in as they came off the bus (identifier, DLC,
/// payload with E2E counter and CRC); the TCU unpacks and checks them itself.
/// Driver inputs: a valid SCU_Driver message (selector lever, mode, tips) takes precedence;
/// `driver` (the hard-wired lever and mode switch) is used whenever SCU_Driver is missing,
/// timed out or failed its E2E check (then the tips of `driver` are used as well).
struct TcuInputs {
  SensorInputs sensors;
  DriverInputs driver;                         ///< hard-wired fallback, see above
  CanFrame rx_frames[kTcuMaxRxFramesPerStep];  ///< received since the last step, in arrival order
  uint32_t rx_frame_count;                     ///< valid entries of rx_frames (clamped to the capacity)
  bool step_overrun;                           ///< scheduler: the previous step missed its 1 ms deadline
};

/// Gear identifiers as used by the state machine and the CAN status message.
enum class Gear : uint8_t { Neutral = 0U, First = 1U, Second = 2U, Third = 3U, Fourth = 4U, Fifth = 5U, Reverse = 6U };

/// Frames the TCU sends per step at most (TCU_Status, TCU_Diag).
constexpr uint32_t kTcuMaxTxFramesPerStep = 2U;

/// Everything the TCU drives in one step. Valve coils are driven by H-bridges: the duty is
/// signed, -1..+1 of the battery voltage (negative = reverse voltage, used to discharge the
/// coil quickly). The target currents are the outer controllers' commands, for telemetry
/// and diagnostics (the plant only sees the duty).
struct TcuOutputs {
  float pcv1_duty;              ///< [-1, 1] H-bridge duty, pressure control valve 1 (towards 2nd/4th)
  float pcv2_duty;              ///< [-1, 1] H-bridge duty, pressure control valve 2 (towards 1st/3rd/5th/R)
  float clutch_valve_duty;      ///< [-1, 1] H-bridge duty, clutch proportional valve
  float pcv1_current_target_A;  ///< current-loop set point, PCV1
  float pcv2_current_target_A;  ///< current-loop set point, PCV2
  float clutch_valve_current_target_A;
  bool sv1_on;                          ///< switch valve 1 energized (gate selection, Table 2.1)
  bool sv2_on;                          ///< switch valve 2 energized
  float engine_torque_request_Nm;       ///< torque limit requested from the engine ECU
  bool torque_intervention_active;      ///< engine must follow engine_torque_request_Nm
  float clutch_target_mm;               ///< clutch release travel commanded (0 closed; feedforward in slip control)
  Gear current_gear;                    ///< engaged gear (state machine)
  Gear target_gear;                     ///< strategy / fault-reaction target
  uint8_t shift_state;                  ///< ShiftState id (gear_shift_state_machine.hpp)
  uint8_t active_dtc_count;             ///< diagnostic trouble codes currently confirmed
  uint8_t fault_reaction_level;         ///< FaultReaction applied (fault_reaction.hpp): 0 none .. 5 clutch open/neutral
  bool warning_lamp;                    ///< transmission warning lamp request
  uint32_t latest_confirmed_dtc;        ///< most recently confirmed DTC since the last clear, 0 = none (TCU_Diag)
  uint8_t latest_confirmed_dtc_status;  ///< its ISO 14229-1 status byte
  CanFrame tx_frames[kTcuMaxTxFramesPerStep];  ///< frames due this step (E2E protected), send in order
  uint32_t tx_frame_count;
};

/// The outputs that leave every actuator de-energized: valves without current, switch
/// valves off, no torque intervention, nothing to send. The TCU falls back to them whenever
/// an input or a computed value cannot be trusted.
constexpr TcuOutputs safe_outputs() {
  TcuOutputs o{};
  o.pcv1_duty = 0.0F;
  o.pcv2_duty = 0.0F;
  o.clutch_valve_duty = 0.0F;
  o.pcv1_current_target_A = 0.0F;
  o.pcv2_current_target_A = 0.0F;
  o.clutch_valve_current_target_A = 0.0F;
  o.sv1_on = false;
  o.sv2_on = false;
  o.engine_torque_request_Nm = 0.0F;
  o.torque_intervention_active = false;
  o.clutch_target_mm = 0.0F;
  o.current_gear = Gear::Neutral;
  o.target_gear = Gear::Neutral;
  o.shift_state = 0U;
  o.active_dtc_count = 0U;
  o.fault_reaction_level = 0U;
  o.warning_lamp = false;
  o.latest_confirmed_dtc = 0U;
  o.latest_confirmed_dtc_status = 0U;
  o.tx_frame_count = 0U;
  return o;
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_TCU_IO_HPP
