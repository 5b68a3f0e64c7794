#include "amtcal/calib/sil/vehicle_shift.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "amtcal/calib/constants.hpp"
#include "amtcal/calib/sil/can_bus_synthesizer.hpp"
#include "amtcal/calib/sil/co_simulation.hpp"
#include "amtcal/calib/sil/driver_pedal.hpp"
#include "amtcal/calib/sil/sil_coupling.hpp"
#include "amtcal/tcu/dem.hpp"

namespace amtcal::calib {
namespace {

constexpr double kSynchronizedSlip_rpm = 30.0;
constexpr double kClutchClosed_mm = 0.3;
constexpr int kTipHold_ms = 50;
constexpr int kCanSettle_ms = 100;  ///< the ECUs' longest cycle time: from here on every message must be valid

tcu::Gear tcu_gear(int g) { return static_cast<tcu::Gear>(std::clamp(g, 0, 5)); }

/// The plant parameters of the run: faults that are properties of the hardware from the start.
plant::PlantParams faulted_params(plant::PlantParams p, const VehicleShiftSetup& s) {
  for (const VehicleFault& f : s.faults) {
    if (f.kind == VehicleFault::Kind::PressureLoss) p.supply.leakage_m3_s_Pa += f.leak_m3_s_Pa;
    if (f.kind == VehicleFault::Kind::BlockedSynchronizer) {
      // A worn-out cone (no friction): the ring never brings delta omega to zero, so it blocks
      // the sleeve at the synchronization point (stage 2/3) for as long as the shift force acts.
      plant::SynchronizerParams& sync = s.target_gear <= 2   ? p.gearbox.sync12
                                        : s.target_gear <= 4 ? p.gearbox.sync34
                                                             : p.gearbox.sync5;
      sync.cone_friction = 0.0;
    }
  }
  return p;
}

bool active(const VehicleFault& f, VehicleFault::Kind kind, int k) { return f.kind == kind && k >= f.start_ms; }

}  // namespace

VehicleShiftSetup default_vehicle_shift_setup() {
  // Thesis §2.3 / Fig. 2.33: "a flat road with a small accelerator position (positive torque)",
  // the shift triggered at about 1650 1/min. The launch needs more pedal than the drive in 1st
  // (30 % holds the engine at 1600 1/min while the clutch slips); at 20 % the engine still gives
  // ~10 N.m (positive torque, the car accelerates slowly) and the comfort 1->2 line there is
  // 15.5 km/h (shift_strategy.hpp), the thesis's shift speed.
  VehicleShiftSetup s;
  s.launch_from_standstill = true;
  s.target_gear = 2;
  s.accelerator_pedal_pct = 30.0;
  s.pedal_after_launch_pct = 20.0;
  s.mode = tcu::DrivingMode::Comfort;
  s.max_ms = 12000;
  return s;
}

BusSignals vehicle_bus_signals(const plant::PlantOutputs& truth, double accelerator_pedal_pct, tcu::DrivingMode mode) {
  BusSignals sig;
  sig.engine_speed_rpm = truth.engine_speed_rpm;
  sig.engine_torque_Nm = truth.engine_torque_Nm;
  sig.accelerator_pedal_pct = accelerator_pedal_pct;
  sig.wheel_speed_rpm = truth.wheel_speed_rpm;
  sig.mode = mode;
  return sig;
}

tcu::ActuatorControlOutput recorded_actuator(const tcu::TcuOutputs& out, const tcu::TcuState& st) {
  tcu::ActuatorControlOutput a{};
  a.pcv1_duty = out.pcv1_duty;
  a.pcv2_duty = out.pcv2_duty;
  a.clutch_valve_duty = out.clutch_valve_duty;
  a.pcv1_current_target_A = out.pcv1_current_target_A;
  a.pcv2_current_target_A = out.pcv2_current_target_A;
  a.clutch_valve_current_target_A = out.clutch_valve_current_target_A;
  a.phase = st.actuator.reference.phase;
  a.position_target_mm = st.actuator.reference.position_mm;
  return a;
}

std::optional<double> trigger_to_engine_sync_s(const VehicleShiftResult& r) {
  if (!r.trigger_s || !r.engine_synchronized_s) return std::nullopt;
  return *r.engine_synchronized_s - *r.trigger_s;
}

VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     TraceRecorder* recorder) {
  return run_vehicle_shift(params, setup, tcu::default_calibration(), recorder);
}

VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     const tcu::TcuCalibration& cal, TraceRecorder* recorder,
                                     const CanFrameObserver& frames) {
  plant::OperatingPoint op = plant::OperatingPoint::neutral_idle_standstill();
  if (!setup.launch_from_standstill) {
    op = plant::OperatingPoint::first_gear_driving(setup.start_engine_speed_rpm);
    op.gear = setup.start_gear;
  }
  plant::Plant plant(faulted_params(params, setup), op);
  plant::SensorModel sensors(setup.seed,
                             setup.noise ? plant::SensorNoiseParams{} : plant::SensorNoiseParams::noiseless());
  for (const VehicleFault& f : setup.faults) {
    if (f.kind == VehicleFault::Kind::Sensor) sensors.add_fault(f.sensor);
  }
  auto st = std::make_unique<tcu::TcuState>();
  tcu::tcu_init(*st);
  // Starting from a driving state: the TCU wakes up knowing the gear it is in (as a TCU reads
  // its position sensors at power-up), the clutch closed and the launch unit inactive.
  if (!setup.launch_from_standstill) tcu::gear_shift_init(st->gear_shift, tcu_gear(setup.start_gear));
  const int from_gear = setup.launch_from_standstill ? 1 : setup.start_gear;
  CanBusSynthesizer bus;
  const double t0 = plant.time_s();
  DriverPedal driver_pedal(setup.accelerator_pedal_pct, setup.pedal_after_launch_pct, cal.launch);

  VehicleShiftResult res;
  std::optional<int> end_ms;
  CoSimulation loop(plant, sensors, setup.battery_voltage_V);
  res.error = loop.run(setup.max_ms, [&](const CoSimStep& step) -> std::optional<plant::PlantInputs> {
    const int k = step.k;
    const plant::PlantOutputs& truth = *step.truth;
    tcu::TcuInputs in{};
    in.sensors = to_tcu_sensors(*step.readings);
    const bool tip = setup.tip_at_ms >= 0 && k >= setup.tip_at_ms && k < setup.tip_at_ms + kTipHold_ms;
    in.driver = tcu::DriverInputs{setup.lever, setup.mode, tip && setup.target_gear > from_gear,
                                  tip && setup.target_gear < from_gear};
    for (const VehicleFault& f : setup.faults) {
      if (f.kind == VehicleFault::Kind::CanMessageLost) {
        bus.set_silent(static_cast<tcu::CanMessage>(f.can_message), k >= f.start_ms);
      }
    }
    BusSignals sig = vehicle_bus_signals(truth, driver_pedal.pedal_pct(), setup.mode);
    sig.lever = setup.lever;
    sig.tip_up = in.driver.tip_up;
    sig.tip_down = in.driver.tip_down;
    bus.fill(static_cast<std::uint32_t>(k), sig, in);
    const tcu::TcuOutputs out = tcu::tcu_step(*st, cal, in);
    if (frames) {
      const double t_s = static_cast<double>(k) * kStep_s;
      for (std::uint32_t i = 0; i < in.rx_frame_count; ++i) frames(t_s, in.rx_frames[i], false);
      for (std::uint32_t i = 0; i < out.tx_frame_count; ++i) frames(t_s, out.tx_frames[i], true);
    }

    const int state = static_cast<int>(out.shift_state);
    if (res.shift_states.empty() || res.shift_states.back() != state) res.shift_states.push_back(state);
    res.max_dtc_count = std::max(res.max_dtc_count, static_cast<int>(out.active_dtc_count));
    res.final_dtc_count = static_cast<int>(out.active_dtc_count);
    res.max_fault_reaction_level = std::max(res.max_fault_reaction_level, static_cast<int>(out.fault_reaction_level));
    res.warning_lamp = res.warning_lamp || out.warning_lamp;
    for (std::uint8_t e = 0; e < tcu::kDemEventCount; ++e) {
      // Set = qualified failed (testFailed, the reaction acts on it) or confirmed.
      const std::uint8_t status = st->shift_management.dem.event[e].status;
      const bool set = (status & (tcu::kDtcTestFailed | tcu::kDtcConfirmed)) != 0U;
      if (set && std::find(res.dtc_events.begin(), res.dtc_events.end(), e) == res.dtc_events.end()) {
        res.dtc_events.push_back(e);
      }
    }
    const tcu::CanInputs& can = st->shift_management_out.can;
    if (k >= kCanSettle_ms && !(can.engine_message_valid && can.pedal_message_valid && can.brake_message_valid)) {
      res.can_always_valid = false;
    }
    res.min_accumulator_pressure_bar = std::min(res.min_accumulator_pressure_bar, truth.accumulator_pressure_bar);
    if (k > 0) res.min_engine_speed_rpm = std::min(res.min_engine_speed_rpm, truth.engine_speed_rpm);
    // Driving in 1st after the launch: the driver lifts the pedal once the clutch has locked up.
    driver_pedal.step(truth);
    const double t = truth.time_s - t0;
    if (!res.trigger_s && out.target_gear == tcu_gear(setup.target_gear) && state != 0 &&
        st->gear_shift.source_gear == tcu_gear(from_gear)) {
      res.trigger_s = t;
      res.n1_at_trigger_rpm = truth.input_shaft_speed_rpm;
      res.ne_at_trigger_rpm = truth.engine_speed_rpm;
      res.engine_torque_at_trigger_Nm = truth.engine_torque_Nm;
    }
    if (res.trigger_s && !res.synchronized_s) {
      const int stage = static_cast<int>(truth.active_sync_stage);
      if (res.sync_stages.empty() || res.sync_stages.back() != stage) res.sync_stages.push_back(stage);
      const bool speeds_met = std::abs(truth.engine_speed_rpm - truth.input_shaft_speed_rpm) < kSynchronizedSlip_rpm;
      if (!res.engine_synchronized_s && truth.engaged_gear == setup.target_gear && speeds_met) {
        res.engine_synchronized_s = t;
        res.n1_at_engine_sync_rpm = truth.input_shaft_speed_rpm;
      }
      if (truth.engaged_gear == setup.target_gear && truth.clutch_position_mm <= kClutchClosed_mm && speeds_met) {
        res.synchronized_s = t;
        res.n1_at_sync_rpm = truth.input_shaft_speed_rpm;
        if (setup.stop_after_shift) end_ms = k + setup.after_shift_ms;
      }
    }
    if (recorder != nullptr) {
      const tcu::ActuatorControlOutput a = recorded_actuator(out, *st);
      recorder->record(SilSample{static_cast<double>(k) * kStep_s, &truth, step.readings, &a,
                                 out.shift_state == static_cast<std::uint8_t>(tcu::ShiftState::Synchronize)});
    }
    res.steps = k;
    res.final_engaged_gear = truth.engaged_gear;
    res.final_tcu_gear = static_cast<int>(out.current_gear);
    res.final_clutch_position_mm = truth.clutch_position_mm;
    res.final_slip_rpm = truth.engine_speed_rpm - truth.input_shaft_speed_rpm;
    if (end_ms && k >= *end_ms) return std::nullopt;
    plant::PlantInputs u = to_plant_inputs(out, setup.battery_voltage_V,
                                           DriverAndRoad{driver_pedal.pedal_pct(), 0.0, setup.road_grade_rad});
    for (const VehicleFault& f : setup.faults) {
      if (!active(f, VehicleFault::Kind::ValveOpenCircuit, k)) continue;
      // Open circuit: the driver's voltage never reaches the coil.
      if (f.valve == 0) u.pcv1_voltage_V = 0.0;
      if (f.valve == 1) u.pcv2_voltage_V = 0.0;
      if (f.valve == 2) u.clutch_valve_voltage_V = 0.0;
    }
    return u;
  });
  if (recorder != nullptr && res.trigger_s) {
    // The trace from the trigger on holds exactly one synchronization request: the measured shift's.
    const int from = setup.launch_from_standstill ? 1 : setup.start_gear;
    EvaluationSettings settings = shift_evaluation_settings(params, from, setup.target_gear);
    settings.acceleration_source = setup.acceleration_source;
    settings.evaluate_from_s = *res.trigger_s;
    res.evaluation_settings = settings;
    res.criteria = evaluate_shift(recorder->shift_trace(), settings);
    if (res.synchronized_s) {
      const ShiftTrace& tr = recorder->shift_trace();
      res.shuffle = evaluate_shuffle(tr.time_s, tr.seat_accel_m_s2, *res.synchronized_s,
                                     1e-3 * static_cast<double>(setup.after_shift_ms));
    }
  }
  return res;
}

}  // namespace amtcal::calib
