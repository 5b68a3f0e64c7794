// The plant's side of the TCU/plant boundary: what the virtual vehicle takes every time it
// is advanced (actuator voltages and switch states from the TCU, driver and road inputs
// from the scenario) and what it gives (physical truth, and the readings of its sensors).
// The plant knows nothing of the TCU; calib/sil_coupling converts between the two sides.
#ifndef AMTCAL_PLANT_PLANT_IO_HPP
#define AMTCAL_PLANT_PLANT_IO_HPP

#include <array>
#include <cstdint>

namespace amtcal::plant {

/// Inputs held constant (zero-order hold) over one advance() call.
struct PlantInputs {
  // From the TCU's power stages.
  double pcv1_voltage_V = 0.0;            ///< H-bridge output voltage on the PCV1 coil (duty x battery)
  double pcv2_voltage_V = 0.0;            ///< H-bridge output voltage on the PCV2 coil
  double clutch_valve_voltage_V = 0.0;    ///< H-bridge output voltage on the clutch proportional valve
  bool sv1_on = false;                    ///< switch valve 1 energized
  bool sv2_on = false;                    ///< switch valve 2 energized
  double engine_torque_request_Nm = 0.0;  ///< TCU torque limit, honoured when intervention is active
  bool torque_intervention_active = false;
  // From the driver and the road (scenario).
  double accelerator_pedal_pct = 0.0;  ///< 0..100
  double brake_pedal_pct = 0.0;        ///< 0..100
  double road_grade_rad = 0.0;         ///< slope angle alpha of eq. 6.1, positive uphill
};

/// Synchronizer stages of thesis §2.1.2 (Fig. 2.13-2.17), plus free (not in contact).
enum class SyncStage : std::uint8_t {
  Free = 0,
  PreSynchronizing = 1,
  Locking = 2,
  Unlocking = 3,
  Meshing = 4,
  Engaged = 5,
};

/// Physical truth after an advance() call, SI-style units with the unit in each name.
struct PlantOutputs {
  double time_s = 0.0;
  // Hydraulics.
  double accumulator_pressure_bar = 0.0;
  bool pump_on = false;
  double pcv1_current_A = 0.0, pcv2_current_A = 0.0, clutch_valve_current_A = 0.0;
  double pcv1_pressure_bar = 0.0, pcv2_pressure_bar = 0.0;  ///< PCV output (shift cylinder chamber) pressure
  double clutch_pressure_bar = 0.0;
  // Shift actuator and synchronizers.
  double gear_position_mm = 0.0;                  ///< shift rod position, sensor frame
  double gate_position_mm = 0.0;                  ///< gate-selection cylinder position, sensor frame
  double shift_force_N = 0.0;                     ///< F_S of eq. 2.6 on the sleeve
  int engaged_gear = 0;                           ///< 0 = neutral, 1..5, -1 = reverse
  SyncStage active_sync_stage = SyncStage::Free;  ///< stage of the synchronizer the sleeve works on
  double sync_speed_difference_rad_s = 0.0;       ///< delta omega of eq. 3.4 for that synchronizer
  double sync_friction_torque_Nm = 0.0;           ///< T_R of eq. 2.8
  // Clutch.
  double clutch_position_mm = 0.0;  ///< release travel, 0 = closed
  double clutch_capacity_Nm = 0.0;  ///< transmissible torque, eq. 2.13
  bool clutch_slipping = false;
  // Engine and driveline.
  double engine_speed_rpm = 0.0;        ///< n_e
  double engine_torque_Nm = 0.0;        ///< delivered engine torque
  double input_shaft_speed_rpm = 0.0;   ///< n1
  double output_shaft_speed_rpm = 0.0;  ///< n2
  double wheel_speed_rpm = 0.0;
  // Vehicle.
  double vehicle_speed_m_s = 0.0;
  double vehicle_accel_m_s2 = 0.0;  ///< longitudinal acceleration of the body
  double seat_accel_m_s2 = 0.0;     ///< seat-rail acceleration after the 20 Hz low-pass (comfort criteria)
};

/// What the sensors report (noise and injected faults applied), same units as PlantOutputs.
struct SensorReadings {
  double gear_position_mm = 0.0;
  double gate_position_mm = 0.0;
  double clutch_position_mm = 0.0;
  double engine_speed_rpm = 0.0;
  double input_shaft_speed_rpm = 0.0;
  double output_shaft_speed_rpm = 0.0;
  double accumulator_pressure_bar = 0.0;
  double pcv1_current_A = 0.0, pcv2_current_A = 0.0, clutch_valve_current_A = 0.0;
  double battery_voltage_V = 0.0;
  double longitudinal_accel_m_s2 = 0.0;
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PLANT_IO_HPP
