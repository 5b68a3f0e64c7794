// The TCU's side of the TCU/plant boundary: what the firmware reads every 1 ms step and
// what it drives. Plain data, fixed-width types, units in every name. The TCU never sees a
// plant type; the SiL coupling (calib/) and the CAN nodes (tools/) fill these structs.
#ifndef AMTCAL_TCU_TCU_IO_HPP
#define AMTCAL_TCU_TCU_IO_HPP

#include <cstdint>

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

/// Signals received from the vehicle CAN bus (engine ECU, brake ECU, cluster), already
/// unpacked by the CAN codec. A message that timed out or failed its E2E check has
/// its valid flag cleared; the values then hold the last good ones.
struct CanInputs {
  float engine_speed_rpm;         ///< engine ECU's own speed signal
  float engine_torque_Nm;         ///< actual indicated engine torque
  float accelerator_pedal_pct;    ///< 0 = released, 100 = full load
  float wheel_speed_front_left_rpm;
  float wheel_speed_front_right_rpm;
  float wheel_speed_rear_left_rpm;
  float wheel_speed_rear_right_rpm;
  bool brake_pressed;
  bool engine_message_valid;      ///< engine speed/torque message OK (E2E and timeout)
  bool pedal_message_valid;       ///< accelerator message OK
  bool brake_message_valid;       ///< brake/wheel speed message OK
};

/// Selector lever position (the driver's gear-range choice).
enum class SelectorLever : uint8_t { Park = 0U, Reverse = 1U, Neutral = 2U, Drive = 3U, Manual = 4U };

/// Driving mode switch: selects the comfort/middle/sport calibration maps.
enum class DrivingMode : uint8_t { Comfort = 0U, Middle = 1U, Sport = 2U };

struct DriverInputs {
  SelectorLever lever;
  DrivingMode mode;
  bool tip_up;    ///< manual upshift request (edge is detected inside the TCU)
  bool tip_down;  ///< manual downshift request
};

/// Everything the TCU reads in one step.
struct TcuInputs {
  SensorInputs sensors;
  CanInputs can;
  DriverInputs driver;
};

/// Gear identifiers as used by the state machine and the CAN status message.
enum class Gear : uint8_t { Neutral = 0U, First = 1U, Second = 2U, Third = 3U, Fourth = 4U, Fifth = 5U, Reverse = 6U };

/// Everything the TCU drives in one step. Valve coils are driven by H-bridges: the duty is
/// signed, -1..+1 of the battery voltage (negative = reverse voltage, used to discharge the
/// coil quickly). The target currents are the outer controllers' commands, for telemetry
/// and diagnostics (the plant only sees the duty).
struct TcuOutputs {
  float pcv1_duty;                   ///< [-1, 1] H-bridge duty, pressure control valve 1 (towards 2nd/4th)
  float pcv2_duty;                   ///< [-1, 1] H-bridge duty, pressure control valve 2 (towards 1st/3rd/5th/R)
  float clutch_valve_duty;           ///< [-1, 1] H-bridge duty, clutch proportional valve
  float pcv1_current_target_A;       ///< current-loop set point, PCV1
  float pcv2_current_target_A;       ///< current-loop set point, PCV2
  float clutch_valve_current_target_A;
  bool sv1_on;                       ///< switch valve 1 energized (gate selection, Table 2.1)
  bool sv2_on;                       ///< switch valve 2 energized
  float engine_torque_request_Nm;    ///< torque limit requested from the engine ECU
  bool torque_intervention_active;   ///< engine must follow engine_torque_request_Nm
  Gear current_gear;
  Gear target_gear;
  uint8_t shift_state;               ///< state-machine state id (see docs/ARCHITECTURE.md)
  uint8_t active_dtc_count;          ///< diagnostic trouble codes currently confirmed
};

/// The outputs that leave every actuator de-energized: valves without current, switch
/// valves off, no torque intervention. The TCU falls back to them whenever an input or a
/// computed value cannot be trusted.
constexpr TcuOutputs safe_outputs() {
  return TcuOutputs{0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, false, false, 0.0F, false,
                    Gear::Neutral, Gear::Neutral, 0U, 0U};
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_TCU_IO_HPP
