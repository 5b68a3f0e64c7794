#include "amtcal/calib/sil/sync_shift.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "amtcal/calib/constants.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"
#include "amtcal/calib/sil/co_simulation.hpp"
#include "amtcal/calib/sil/ring_locks.hpp"
#include "amtcal/calib/sil/sil_coupling.hpp"
#include "amtcal/plant/gearbox.hpp"
#include "amtcal/plant/sensors.hpp"
#include "amtcal/tcu/asmc.hpp"
#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/sync_speed_difference.hpp"
#include "amtcal/tcu/sync_valves.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal::calib {
namespace {

/// The bench holds the clutch open with its valve towards supply (as the plant's own shift
/// tests do): the piston sits on its stop, no flow, no torque. The TCU's clutch controller is
/// not part of the synchronizer shift (its Position mode did not hold the clutch open on this
/// plant: the clutch closed within 40 ms of the trigger).
constexpr double kClutchHeldOpen_V = 10.0;

void check_gear(int gear, const char* field) {
  if (gear < 1 || gear > 5) throw std::invalid_argument(std::string(field) + " must be a forward gear 1..5");
}

/// Table 2.1: switch valves per gate (1/2 off/off, 3/4 on/on, 5 off/on).
void select_gate(tcu::TcuOutputs& out, int gear) {
  out.sv1_on = (gear == 3 || gear == 4);
  out.sv2_on = (gear >= 3);
}

plant::OperatingPoint operating_point(const plant::PlantParams& p, const SyncBenchSetup& s) {
  check_gear(s.from_gear, "from_gear");
  check_gear(s.to_gear, "to_gear");
  if (s.from_gear == s.to_gear) throw std::invalid_argument("from_gear and to_gear must differ");
  if (!(s.input_shaft_speed_rpm > 0.0)) throw std::invalid_argument("input_shaft_speed_rpm must be positive");
  if (s.settle_ms < 1) throw std::invalid_argument("settle_ms must be at least 1");
  plant::OperatingPoint op;
  op.gear = 0;
  op.clutch_closed = false;
  op.engine_speed_rpm = s.input_shaft_speed_rpm;
  op.input_shaft_speed_rpm = s.input_shaft_speed_rpm;
  // Vehicle speed at which the input shaft turns at n1 in the from gear.
  const double wheel_rad_s =
      s.input_shaft_speed_rpm * kPi / 30.0 / plant::gear_ratio(p.gearbox, s.from_gear) / p.gearbox.final_drive_ratio;
  op.vehicle_speed_m_s = wheel_rad_s * p.driveline.vehicle.tyre_dynamic_radius_m;
  op.accumulator_pressure_bar = s.accumulator_pressure_bar;
  op.output_speed_held = s.output_speed_held;
  return op;
}

tcu::ActuatorMeasurements measurements(const tcu::SensorInputs& s, int to_gear) {
  const tcu::Gear g = tcu::forward_gear(static_cast<std::uint32_t>(to_gear));
  const float dw = tcu::sync_speed_difference_rad_s(g, s.input_shaft_speed_rpm, s.output_shaft_speed_rpm);
  return tcu::ActuatorMeasurements{s.gear_position_mm,
                                   s.clutch_position_mm,
                                   dw,
                                   s.engine_speed_rpm - s.input_shaft_speed_rpm,
                                   s.pcv1_current_A,
                                   s.pcv2_current_A,
                                   s.clutch_valve_current_A,
                                   s.battery_voltage_V};
}

plant::PlantInputs bench_inputs(const tcu::ActuatorControlOutput& a, const SyncBenchSetup& setup) {
  const int gear = setup.to_gear;
  tcu::TcuOutputs out = tcu::safe_outputs();
  out.pcv1_duty = a.pcv1_duty;
  out.pcv2_duty = a.pcv2_duty;
  out.pcv1_current_target_A = a.pcv1_current_target_A;
  out.pcv2_current_target_A = a.pcv2_current_target_A;
  select_gate(out, gear);
  plant::PlantInputs in = to_plant_inputs(out, setup.battery_voltage_V, DriverAndRoad{0.0, 0.0, setup.road_grade_rad});
  in.clutch_valve_voltage_V = kClutchHeldOpen_V;
  return in;
}

}  // namespace

const char* controller_name(SyncController c) {
  switch (c) {
    case SyncController::Asmc:
      return "asmc";
    case SyncController::AsmcNoFuzzy:
      return "asmc-nofuzzy";
    case SyncController::AsmcNoSmpc:
      return "asmc-nosmpc";
    case SyncController::Pi:
      return "pi";
  }
  return "?";
}

std::optional<SyncController> controller_from_name(std::string_view name) {
  for (SyncController c : all_controllers()) {
    if (name == controller_name(c)) return c;
  }
  return std::nullopt;
}

const std::vector<SyncController>& all_controllers() {
  static const std::vector<SyncController> v{SyncController::Asmc, SyncController::AsmcNoFuzzy,
                                             SyncController::AsmcNoSmpc, SyncController::Pi};
  return v;
}

tcu::ActuatorCalibration actuator_calibration_for(SyncController c, const tcu::ActuatorCalibration& base) {
  tcu::ActuatorCalibration cal = base;
  cal.asmc.fuzzy_enabled = c != SyncController::AsmcNoFuzzy;
  cal.asmc.smpc_enabled = c != SyncController::AsmcNoSmpc;
  cal.use_pi_baseline = c == SyncController::Pi;
  return cal;
}

tcu::ActuatorCalibration run_calibration(const SyncShiftRun& run) {
  return run.calibration ? *run.calibration : actuator_calibration_for(run.controller);
}

bool SyncShiftResult::completed(int to_gear) const { return failure(to_gear).empty(); }

int SyncShiftResult::ring_locks() const { return ring_locks_in_engagement(stage_sequence); }

double SyncShiftResult::current_target_variation_A_s() const {
  return steps > 0 ? current_target_variation_A / (static_cast<double>(steps) * kStep_s) : 0.0;
}

std::string SyncShiftResult::failure(int to_gear) const {
  if (error) return error->describe();
  if (!criteria.shift_ok) return "shift failed: " + criteria.failure;
  if (final_engaged_gear != to_gear) {
    return "shift failed: gear " + std::to_string(to_gear) +
           " not engaged at the end (engaged: " + std::to_string(final_engaged_gear) + ")";
  }
  return {};
}

SyncShiftBench::SyncShiftBench(const plant::PlantParams& params, const SyncBenchSetup& setup)
    : params_(params), setup_(setup), plant_(std::make_unique<plant::Plant>(params, operating_point(params, setup))) {
  // Settle in neutral: the TCU holds the sleeve at neutral and the clutch open, switch valves
  // select the target gear's gate; noise-free sensors (noise starts with each run's seed).
  tcu::ActuatorControlState act{};
  tcu::actuator_control_init(act);
  tcu::InputConditioningState cond{};
  tcu::input_conditioning_init(cond);
  const tcu::ActuatorCalibration cal = tcu::default_actuator_calibration();
  const tcu::ActuatorCommand hold{
      tcu::SyncMode::Hold,       tcu::Gear::Neutral, cal.trajectory.neutral_mm, tcu::ClutchMode::Off, 0.0F, 0.0F,
      tcu::TrajectoryDurations{}};
  plant::SensorModel sensors(0, plant::SensorNoiseParams::noiseless());
  CoSimulation loop(*plant_, sensors, setup_.battery_voltage_V);
  const std::optional<SilError> error =
      loop.run(setup_.settle_ms - 1, [&](const CoSimStep& step) -> std::optional<plant::PlantInputs> {
        const tcu::SensorInputs s = tcu::input_conditioning_step(cond, to_tcu_sensors(*step.readings));
        return bench_inputs(tcu::actuator_control_step(act, cal, hold, measurements(s, setup_.to_gear)), setup_);
      });
  if (error) throw std::runtime_error("settling before the shift: " + error->describe());
  pre_ = PreShiftState{plant_->snapshot(), act, cond};
}

SyncShiftBench::SyncShiftBench(const plant::PlantParams& params, const SyncBenchSetup& setup,
                               const PreShiftState& pre_shift)
    : params_(params),
      setup_(setup),
      plant_(std::make_unique<plant::Plant>(params, operating_point(params, setup))),
      pre_(pre_shift) {
  plant_->restore(pre_.plant);
}

EvaluationSettings shift_evaluation_settings(int from_gear, int to_gear) {
  const tcu::TrajectoryParams tp = tcu::default_actuator_calibration().trajectory;
  const tcu::ValveChannel main = tcu::main_valve_for_gear(tcu::forward_gear(static_cast<std::uint32_t>(to_gear)));
  const double d =
      static_cast<double>(tcu::valve_direction(main, tcu::default_actuator_calibration().pcv1_increases_position));
  EvaluationSettings s;
  s.neutral_position_mm = static_cast<double>(tp.neutral_mm);
  // The plant's ring contact is where the TCU's trajectory puts the sync position (3 mm, SPEC §3.9).
  s.sync_position_mm = s.neutral_position_mm + d * static_cast<double>(tp.sync_offset_mm);
  s.end_position_mm = s.neutral_position_mm + d * static_cast<double>(tp.end_offset_mm);
  // t_end: the sleeve inside the TCU's own "engaged" window around the end position (past the
  // dog contact at 6.1 mm); a sleeve that is in gear but not pressed onto the end stop is shifted.
  s.end_tolerance_mm = static_cast<double>(tcu::default_shift_feedback_params().sleeve_engaged_tolerance_mm);
  if (from_gear >= 1) s.k_sign = to_gear > from_gear ? -1 : 1;  // eq. 4.1: -1 upshift, +1 downshift
  return s;
}

EvaluationSettings shift_evaluation_settings(const plant::PlantParams& params, int from_gear, int to_gear) {
  EvaluationSettings s = shift_evaluation_settings(from_gear, to_gear);
  s.output_speed_to_road_m_rad = plant::output_speed_to_road_m_rad(params);
  // The plant's dog contact, on the side the sync and end positions lie (sensor frame, mm).
  const double d = s.end_position_mm >= s.neutral_position_mm ? 1.0 : -1.0;
  s.dog_contact_position_mm = s.neutral_position_mm + d * 1e3 * params.gearbox.travel.dog_contact_m;
  return s;
}

EvaluationSettings SyncShiftBench::evaluation_settings() const {
  return shift_evaluation_settings(params_, setup_.from_gear, setup_.to_gear);
}

tcu::TrajectoryDurations SyncShiftBench::shift_durations(const SyncShiftRun& run,
                                                         const tcu::ActuatorCalibration& cal) const {
  if (run.from_maps) {
    const TrajectoryFromMaps& m = *run.from_maps;
    bool from_map = false;
    return tcu::shift_trajectory_durations(
        m.maps, cal.trajectory, tcu::forward_gear(static_cast<std::uint32_t>(setup_.from_gear)),
        tcu::forward_gear(static_cast<std::uint32_t>(setup_.to_gear)), m.kind, m.mode,
        pre_.conditioning.last_good.input_shaft_speed_rpm, m.input_torque_Nm, from_map);
  }
  const tcu::TrajectoryDurations d{static_cast<float>(run.t1_ms), static_cast<float>(run.t2_ms),
                                   static_cast<float>(run.t3_ms)};
  for (float t : {d.t1_ms, d.t2_ms, d.t3_ms}) {
    if (!is_trajectory_duration(static_cast<double>(t))) {
      throw std::invalid_argument(trajectory_duration_range_error());
    }
  }
  return d;
}

SyncShiftResult SyncShiftBench::run(const SyncShiftRun& run, bool measure_time) {
  return this->run(run, own_recorder_, measure_time);
}

SyncShiftResult SyncShiftBench::run(const SyncShiftRun& run, TraceRecorder& recorder, bool measure_time) {
  if (run.tail_ms < 0) throw std::invalid_argument("tail_ms must not be negative");
  const tcu::ActuatorCalibration cal = run_calibration(run);
  const tcu::TrajectoryDurations durations = shift_durations(run, cal);
  plant_->restore(pre_.plant);
  tcu::ActuatorControlState act = pre_.actuator;
  tcu::InputConditioningState cond = pre_.conditioning;
  plant::SensorModel sensors(run.seed, run.noise ? plant::SensorNoiseParams{} : plant::SensorNoiseParams::noiseless());
  // The durations reach the actuator control through the command, as in tcu_step.
  const tcu::ActuatorCommand cmd{tcu::SyncMode::Shift,
                                 tcu::forward_gear(static_cast<std::uint32_t>(setup_.to_gear)),
                                 cal.trajectory.neutral_mm,
                                 tcu::ClutchMode::Off,
                                 0.0F,
                                 0.0F,
                                 durations};
  // The trajectory advances in whole 1 ms steps.
  const int steps =
      static_cast<int>(std::ceil(static_cast<double>(durations.t1_ms) + static_cast<double>(durations.t2_ms) +
                                 static_cast<double>(durations.t3_ms))) +
      run.tail_ms;

  const EvaluationSettings settings = evaluation_settings();
  const double end_progress_mm =
      std::abs(settings.end_position_mm - settings.neutral_position_mm) - settings.end_tolerance_mm;
  std::optional<double> stop_at_s;  // set once the criteria are known (stop_once_evaluated)

  SyncShiftResult result;
  recorder.clear();
  recorder.reserve(static_cast<std::size_t>(steps) + 1U);
  float last_pcv1_target_A = 0.0F, last_pcv2_target_A = 0.0F;  // of the previous step (valve effort)
  CoSimulation loop(*plant_, sensors, setup_.battery_voltage_V);
  loop.measure_time(measure_time);
  if (run.plant_input_observer) loop.on_advance(run.plant_input_observer);
  result.error = loop.run(steps, [&](const CoSimStep& step) -> std::optional<plant::PlantInputs> {
    const int k = step.k;
    const plant::PlantOutputs& truth = *step.truth;
    const tcu::SensorInputs s = tcu::input_conditioning_step(cond, to_tcu_sensors(*step.readings));
    const tcu::ActuatorControlOutput a = tcu::actuator_control_step(act, cal, cmd, measurements(s, setup_.to_gear));
    if (k > 0) {
      result.current_target_variation_A +=
          std::abs(static_cast<double>(a.pcv1_current_target_A) - static_cast<double>(last_pcv1_target_A)) +
          std::abs(static_cast<double>(a.pcv2_current_target_A) - static_cast<double>(last_pcv2_target_A));
    }
    last_pcv1_target_A = a.pcv1_current_target_A;
    last_pcv2_target_A = a.pcv2_current_target_A;

    const bool synchronizing = a.phase == tcu::TrajectoryPhase::PreSync || a.phase == tcu::TrajectoryPhase::Sync ||
                               a.phase == tcu::TrajectoryPhase::PostSync;
    recorder.record(SilSample{static_cast<double>(k) * kStep_s, &truth, step.readings, &a, synchronizing});
    const int stage = static_cast<int>(truth.active_sync_stage);
    if (result.stage_sequence.empty() || result.stage_sequence.back() != stage) result.stage_sequence.push_back(stage);
    result.final_engaged_gear = truth.engaged_gear;
    result.steps = k;
    if (k == steps) return std::nullopt;
    if (run.stop_once_evaluated) {
      // Cheap test first (sleeve in the end window, gear in); then the evaluator says whether and
      // where t_end is. It is called again only if the phases were not complete yet.
      const double t_s = static_cast<double>(k) * kStep_s;
      if (!stop_at_s && truth.engaged_gear == setup_.to_gear &&
          std::abs(recorder.shift_trace().gear_position_mm.back() - settings.neutral_position_mm) >= end_progress_mm) {
        const ShiftCriteria c = evaluate_shift(recorder.shift_trace(), settings);
        if (c.shift_ok) stop_at_s = c.t_end_s + 1e-3 * kEvaluatedMargin_ms;
      }
      if (stop_at_s && t_s >= *stop_at_s) return std::nullopt;
    }
    return bench_inputs(a, setup_);
  });
  result.tcu_cpu_s = loop.tcu_cpu_s();
  result.plant_cpu_s = loop.plant_cpu_s();
  if (!result.error) result.criteria = evaluate_shift(recorder.shift_trace(), settings);
  return result;
}

}  // namespace amtcal::calib
