// SiL run kind (b), the vehicle shift: the complete TCU (`tcu::tcu_step`: conditioning, CAN
// reception with E2E, strategy, gear-shift state machine, launch, actuator control) against the
// plant with engine, driveline and vehicle: launch from standstill (or start driving in 1st),
// drive with a constant pedal until the strategy upshifts 1->2 (thesis Fig. 2.33).
// Same coupling as the synchronizer shift (docs/SCENARIOS.md §1); the CAN inputs go in as
// frames through the TCU's codec (CanBusSynthesizer).
#ifndef AMTCAL_CALIB_VEHICLE_SHIFT_HPP
#define AMTCAL_CALIB_VEHICLE_SHIFT_HPP

#include <cstdint>
#include <optional>
#include <vector>

#include "amtcal/calib/sil_trace_recorder.hpp"
#include "amtcal/calib/sync_shift.hpp"
#include "amtcal/plant/plant.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal::calib {

struct VehicleShiftSetup {
  bool launch_from_standstill = true;  ///< else start in 1st with the clutch closed at start_engine_speed_rpm
  double start_engine_speed_rpm = 1200.0;
  double accelerator_pedal_pct = 30.0;
  double road_grade_rad = 0.0;
  tcu::DrivingMode mode = tcu::DrivingMode::Middle;
  double battery_voltage_V = 13.5;
  int max_ms = 8000;         ///< give up after this
  int after_shift_ms = 300;  ///< simulated after the first 1->2 shift has ended
  bool noise = false;
  std::uint64_t seed = 1;
};

struct VehicleShiftResult {
  std::optional<SilError> error;
  int steps = 0;
  std::optional<double> trigger_s;       ///< the state machine leaves Idle for the 1->2 shift
  std::optional<double> synchronized_s;  ///< after the trigger: 2nd engaged, clutch closed, |n_e - n1| < 30 1/min
  double n1_at_sync_rpm = 0.0;
  double n1_at_trigger_rpm = 0.0;
  int final_engaged_gear = 0;  ///< plant truth
  int final_tcu_gear = 0;      ///< TcuOutputs::current_gear
  double final_clutch_position_mm = 0.0;
  double final_slip_rpm = 0.0;  ///< n_e - n1 at the end
  int max_dtc_count = 0;
  bool can_always_valid = true;               ///< every received CAN message passed E2E and timeout, every step
  double min_accumulator_pressure_bar = 1e9;  ///< plant truth over the run
  std::vector<int> shift_states;              ///< ShiftState ids in the order seen (repeats merged)
};

/// Runs the scenario with the TCU's default calibration; `recorder` (optional) gets every step.
VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     TraceRecorder* recorder = nullptr);
/// The same with a given TCU calibration.
VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     const tcu::TcuCalibration& calibration, TraceRecorder* recorder);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_VEHICLE_SHIFT_HPP
