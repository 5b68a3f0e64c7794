#include "amtcal/calib/vehicle_shift.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "amtcal/calib/can_bus_synthesizer.hpp"
#include "amtcal/calib/sil_coupling.hpp"
#include "amtcal/plant/sensors.hpp"

namespace amtcal::calib {
namespace {

constexpr double kStep_s = 1e-3;
constexpr double kSynchronizedSlip_rpm = 30.0;
constexpr double kClutchClosed_mm = 0.3;

}  // namespace

VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     TraceRecorder* recorder) {
  return run_vehicle_shift(params, setup, tcu::default_calibration(), recorder);
}

VehicleShiftResult run_vehicle_shift(const plant::PlantParams& params, const VehicleShiftSetup& setup,
                                     const tcu::TcuCalibration& cal, TraceRecorder* recorder) {
  const plant::OperatingPoint op = setup.launch_from_standstill
                                       ? plant::OperatingPoint::neutral_idle_standstill()
                                       : plant::OperatingPoint::first_gear_driving(setup.start_engine_speed_rpm);
  plant::Plant plant(params, op);
  plant::SensorModel sensors(setup.seed,
                             setup.noise ? plant::SensorNoiseParams{} : plant::SensorNoiseParams::noiseless());
  auto st = std::make_unique<tcu::TcuState>();
  tcu::tcu_init(*st);
  CanBusSynthesizer bus;
  const DriverAndRoad scene{setup.accelerator_pedal_pct, 0.0, setup.road_grade_rad};
  const double t0 = plant.time_s();

  VehicleShiftResult res;
  std::optional<int> end_ms;
  for (int k = 0; k <= setup.max_ms; ++k) {
    const plant::PlantOutputs truth = plant.outputs();
    const plant::SensorReadings r = sensors.read(truth, setup.battery_voltage_V, truth.time_s);
    tcu::TcuInputs in{};
    in.sensors = to_tcu_sensors(r);
    in.driver = tcu::DriverInputs{tcu::SelectorLever::Drive, setup.mode, false, false};
    BusSignals sig;
    sig.engine_speed_rpm = truth.engine_speed_rpm;
    sig.engine_torque_Nm = truth.engine_torque_Nm;
    sig.accelerator_pedal_pct = setup.accelerator_pedal_pct;
    sig.wheel_speed_rpm = truth.wheel_speed_rpm;
    sig.mode = setup.mode;
    bus.fill(static_cast<std::uint32_t>(k), sig, in);
    const tcu::TcuOutputs out = tcu::tcu_step(*st, cal, in);

    const int state = static_cast<int>(out.shift_state);
    if (res.shift_states.empty() || res.shift_states.back() != state) res.shift_states.push_back(state);
    res.max_dtc_count = std::max(res.max_dtc_count, static_cast<int>(out.active_dtc_count));
    // The ECUs' first frames arrive in this step; from the longest cycle time on all must be valid.
    const tcu::CanInputs& can = st->shift_management_out.can;
    if (k >= 100 && !(can.engine_message_valid && can.pedal_message_valid && can.brake_message_valid)) {
      res.can_always_valid = false;
    }
    res.min_accumulator_pressure_bar = std::min(res.min_accumulator_pressure_bar, truth.accumulator_pressure_bar);
    const double t = truth.time_s - t0;
    if (!res.trigger_s && out.target_gear == tcu::Gear::Second && state != 0) {
      res.trigger_s = t;
      res.n1_at_trigger_rpm = truth.input_shaft_speed_rpm;
    }
    if (res.trigger_s && !res.synchronized_s && truth.engaged_gear == 2 &&
        truth.clutch_position_mm <= kClutchClosed_mm &&
        std::abs(truth.engine_speed_rpm - truth.input_shaft_speed_rpm) < kSynchronizedSlip_rpm) {
      res.synchronized_s = t;
      res.n1_at_sync_rpm = truth.input_shaft_speed_rpm;
      end_ms = k + setup.after_shift_ms;
    }
    if (recorder != nullptr) {
      tcu::ActuatorControlOutput a{};
      a.pcv1_duty = out.pcv1_duty;
      a.pcv2_duty = out.pcv2_duty;
      a.clutch_valve_duty = out.clutch_valve_duty;
      a.pcv1_current_target_A = out.pcv1_current_target_A;
      a.pcv2_current_target_A = out.pcv2_current_target_A;
      a.clutch_valve_current_target_A = out.clutch_valve_current_target_A;
      a.phase = st->actuator.reference.phase;
      a.position_target_mm = st->actuator.reference.position_mm;
      recorder->record(SilSample{static_cast<double>(k) * kStep_s, &truth, &r, &a,
                                 out.shift_state == static_cast<std::uint8_t>(tcu::ShiftState::Synchronize)});
    }
    res.steps = k;
    res.final_engaged_gear = truth.engaged_gear;
    res.final_tcu_gear = static_cast<int>(out.current_gear);
    res.final_clutch_position_mm = truth.clutch_position_mm;
    res.final_slip_rpm = truth.engine_speed_rpm - truth.input_shaft_speed_rpm;
    if (end_ms && k >= *end_ms) break;
    const plant::AdvanceResult step = plant.advance(to_plant_inputs(out, setup.battery_voltage_V, scene), kStep_s);
    if (!step.ok()) {
      const plant::PlantError& e = step.error();
      res.error = SilError{e.time_s, e.component, e.solver_flag, e.message};
      break;
    }
  }
  return res;
}

}  // namespace amtcal::calib
