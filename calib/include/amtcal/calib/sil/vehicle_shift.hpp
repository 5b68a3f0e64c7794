// SiL run kind (b), the vehicle shift: the complete TCU (`tcu::tcu_step`: conditioning, CAN
// reception with E2E, strategy, gear-shift state machine, launch, actuator control) against the
// plant with engine, driveline and vehicle. Either a launch from standstill followed by driving
// in 1st until the strategy upshifts 1->2 (thesis Fig. 2.33), or a start in any gear from a
// driving state (clutch closed, TCU initialized to that gear) and one shift to a target gear,
// requested by the strategy (lever D) or by a tip (lever M). Faults (sensor, valve, supply,
// synchronizer, CAN) can be injected at a time; docs/SCENARIOS.md §1 and §7.
// Same coupling as the synchronizer shift (docs/SCENARIOS.md §1); the CAN inputs go in as
// frames through the TCU's codec (CanBusSynthesizer).
#ifndef AMTCAL_CALIB_VEHICLE_SHIFT_HPP
#define AMTCAL_CALIB_VEHICLE_SHIFT_HPP

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "amtcal/calib/quality/shuffle.hpp"
#include "amtcal/calib/sil/can_bus_synthesizer.hpp"
#include "amtcal/calib/sil/sil_trace_recorder.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/plant/plant.hpp"
#include "amtcal/plant/sensors.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal::calib {

/// A fault injected into the vehicle run (docs/DIAGNOSTICS.md for the TCU's reactions).
struct VehicleFault {
  enum class Kind : std::uint8_t {
    None = 0,
    Sensor,               ///< plant::SensorFault `sensor` (stuck, offset, noise, dropout)
    ValveOpenCircuit,     ///< coil `valve` (0 PCV1, 1 PCV2, 2 clutch valve) disconnected: 0 V reaches it
    PressureLoss,         ///< accumulator leak of `leak_m3_s_Pa` (a burst line), pump still running
    BlockedSynchronizer,  ///< the target gear's synchronizer ring cannot index (plant gearbox)
    CanMessageLost,       ///< the ECU frame `can_message` (0 engine, 1 pedal, 2 brake/wheels) stops
  };
  Kind kind = Kind::None;
  int start_ms = 0;  ///< active from this step on (sensor faults use the SensorFault window)
  plant::SensorFault sensor{};
  int valve = 0;
  double leak_m3_s_Pa = 0.0;
  int can_message = 0;
};

struct VehicleShiftSetup {
  bool launch_from_standstill = true;  ///< else start in start_gear with the clutch closed at start_engine_speed_rpm
  int start_gear = 1;                  ///< 1..5 (ignored for a launch: neutral at standstill)
  int target_gear = 2;                 ///< the shift measured: the first one into this gear
  double start_engine_speed_rpm = 1200.0;
  double accelerator_pedal_pct = 30.0;
  /// Pedal once the launch unit has locked the clutch up (driving in 1st); unset: unchanged.
  std::optional<double> pedal_after_launch_pct;
  double road_grade_rad = 0.0;
  tcu::DrivingMode mode = tcu::DrivingMode::Middle;
  tcu::SelectorLever lever = tcu::SelectorLever::Drive;
  int tip_at_ms = -1;  ///< lever M: tip (up if target_gear > start gear, else down) held 50 ms from here
  double battery_voltage_V = 13.5;
  int max_ms = 8000;             ///< give up after this
  int after_shift_ms = 300;      ///< simulated after the measured shift has synchronized
  bool stop_after_shift = true;  ///< false: always simulate max_ms (fault scenarios: the reaction takes time)
  bool noise = false;
  std::uint64_t seed = 1;
  std::vector<VehicleFault> faults;
  /// a(t) of the measured shift's criteria (shift_quality.hpp); seat by default.
  AccelerationSource acceleration_source = AccelerationSource::Seat;
};

struct VehicleShiftResult {
  std::optional<SilError> error;
  int steps = 0;
  std::optional<double> trigger_s;       ///< the state machine leaves Idle for the shift into target_gear
  std::optional<double> synchronized_s;  ///< after the trigger: target engaged, clutch closed, |n_e - n1| < 30 1/min
  double n1_at_sync_rpm = 0.0;
  /// Thesis Fig. 2.33's "engine speed synchronized": after the trigger, the first step with the
  /// target gear engaged and |n_e - n1| < 30 1/min (the clutch may still be closing), and n1 there.
  std::optional<double> engine_synchronized_s;
  double n1_at_engine_sync_rpm = 0.0;
  double n1_at_trigger_rpm = 0.0;
  double ne_at_trigger_rpm = 0.0;
  double engine_torque_at_trigger_Nm = 0.0;  ///< plant truth: > 0 power, < 0 overrun
  int final_engaged_gear = 0;                ///< plant truth
  int final_tcu_gear = 0;                    ///< TcuOutputs::current_gear
  double final_clutch_position_mm = 0.0;
  double final_slip_rpm = 0.0;        ///< n_e - n1 at the end
  double min_engine_speed_rpm = 1e9;  ///< over the run, after the start
  int max_dtc_count = 0;
  int final_dtc_count = 0;
  int max_fault_reaction_level = 0;           ///< TcuOutputs::fault_reaction_level
  bool warning_lamp = false;                  ///< requested at any step
  bool can_always_valid = true;               ///< every received CAN message passed E2E and timeout, every step
  double min_accumulator_pressure_bar = 1e9;  ///< plant truth over the run
  std::vector<int> shift_states;              ///< ShiftState ids in the order seen (repeats merged)
  std::vector<int> sync_stages;               ///< plant synchronizer stages after the trigger (repeats merged)
  /// Shift-quality criteria of the measured shift (chapter 4), evaluated on the recorder's trace
  /// from the trigger on; only when a recorder was given and the shift was triggered.
  std::optional<ShiftCriteria> criteria;
  /// Driveline shuffle on the seat acceleration from the synchronization (clutch locked up) over
  /// the after_shift_ms simulated after it (quality/shuffle.hpp); only with a recorder.
  std::optional<ShuffleCriteria> shuffle;
  /// What `criteria` were evaluated with (the shift's phase positions and K, from the trigger on):
  /// the trace file's header, so that `amtcal-calib evaluate` finds the same shift.
  std::optional<EvaluationSettings> evaluation_settings;
  std::vector<std::uint8_t> dtc_events;  ///< DemEvent ids failed (testFailed) or confirmed at any step (each once)
};

/// Runs the scenario with the TCU's default calibration; `recorder` (optional) gets every step.
VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     TraceRecorder* recorder = nullptr);
/// Sees every frame of the run's in-process TCU bus: the step's time since the start [s], the frame,
/// and whether the TCU sent it (else the TCU received it in that step).
using CanFrameObserver = std::function<void(double time_s, const tcu::CanFrame& frame, bool sent_by_tcu)>;

/// The same with a given TCU calibration; `frames` (optional) sees the bus.
VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     const tcu::TcuCalibration& calibration, TraceRecorder* recorder,
                                     const CanFrameObserver& frames = {});

/// The thesis's default vehicle shift (Fig. 2.33): launch from standstill with 30 % pedal,
/// comfort mode, drive in 1st at 20 % pedal, the strategy's power upshift 1->2 on a flat road.
VehicleShiftSetup default_vehicle_shift_setup();

/// Trigger to engine-speed synchronization (Fig. 2.33), s (nullopt when either is missing).
std::optional<double> trigger_to_engine_sync_s(const VehicleShiftResult& r);

/// The vehicle ECUs' signals synthesized from the plant (engine speed and torque, wheel speed)
/// with the driver's pedal and mode; lever Drive, no tip requests.
BusSignals vehicle_bus_signals(const plant::PlantOutputs& truth, double accelerator_pedal_pct, tcu::DrivingMode mode);

/// The TCU's actuator command and trajectory reference as the trace recorder takes them.
tcu::ActuatorControlOutput recorded_actuator(const tcu::TcuOutputs& out, const tcu::TcuState& st);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_VEHICLE_SHIFT_HPP
