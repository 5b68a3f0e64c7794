#include "amtcal/plant/plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "amtcal/plant/constants.hpp"
#include "amtcal/plant/gearbox.hpp"
#include "amtcal/plant/synchronizer.hpp"
#include "plant_model.hpp"

namespace amtcal::plant {

namespace {

constexpr double kBarPerPa = 1e-5;

bool same_inputs(const PlantInputs& a, const PlantInputs& b) {
  return a.pcv1_voltage_V == b.pcv1_voltage_V && a.pcv2_voltage_V == b.pcv2_voltage_V &&
         a.clutch_valve_voltage_V == b.clutch_valve_voltage_V && a.sv1_on == b.sv1_on && a.sv2_on == b.sv2_on &&
         a.engine_torque_request_Nm == b.engine_torque_request_Nm &&
         a.torque_intervention_active == b.torque_intervention_active &&
         a.accelerator_pedal_pct == b.accelerator_pedal_pct && a.brake_pedal_pct == b.brake_pedal_pct &&
         a.road_grade_rad == b.road_grade_rad;
}

// Returns an empty string for valid inputs, else what is wrong with them.
std::string check_inputs(const PlantInputs& u, double dt_s, double max_dt_s) {
  const auto bad = [](const char* name, double v, const char* why) {
    return std::string(name) + " = " + std::to_string(v) + " " + why;
  };
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return bad("dt_s", dt_s, "(the time step must be finite and positive)");
  if (dt_s > max_dt_s) return bad("dt_s", dt_s, "(longer than SolverParams::max_advance_s)");
  const struct {
    const char* name;
    double value;
    double lo, hi;
  } fields[] = {
      {"pcv1_voltage_V", u.pcv1_voltage_V, -60.0, 60.0},
      {"pcv2_voltage_V", u.pcv2_voltage_V, -60.0, 60.0},
      {"clutch_valve_voltage_V", u.clutch_valve_voltage_V, -60.0, 60.0},
      {"engine_torque_request_Nm", u.engine_torque_request_Nm, -1000.0, 1000.0},
      {"accelerator_pedal_pct", u.accelerator_pedal_pct, 0.0, 100.0},
      {"brake_pedal_pct", u.brake_pedal_pct, 0.0, 100.0},
      {"road_grade_rad", u.road_grade_rad, -0.6, 0.6},
  };
  for (const auto& f : fields) {
    if (!std::isfinite(f.value)) return bad(f.name, f.value, "(not a finite number)");
    if (f.value < f.lo || f.value > f.hi) {
      return bad(f.name, f.value, ("(outside " + std::to_string(f.lo) + " .. " + std::to_string(f.hi) + ")").c_str());
    }
  }
  return {};
}

// Flywheel and disc take the common speed that conserves their momentum.
void join_clutch_speeds(const DrivelineParams& p, Eigen::VectorXd& x) {
  const double jf = flywheel_inertia_kg_m2(p);
  const double jd = p.clutch_disc_inertia_kg_m2;
  const double w = (jf * x[kFlywheelSpeed] + jd * x[kDiscSpeed]) / (jf + jd);
  if (!p.crankshaft_compliance) x[kEngineSpeed] = w;  // one rigid body with the flywheel
  x[kFlywheelSpeed] = w;
  x[kDiscSpeed] = w;
}

void stick_clutch(const DrivelineParams& p, Eigen::VectorXd& x, DrivelineModes& m) {
  join_clutch_speeds(p, x);
  m.clutch = ClutchMode::Stuck;
}

// Slip the way the torque needed to stick points; with the plate lifted off the clutch is open.
void slip_clutch(DrivelineModes& m, double t_stick_Nm, double lift_off_m) {
  m.clutch = lift_off_m >= kClutchOpenHysteresis_m ? ClutchMode::Open : ClutchMode::Slipping;
  m.slip_sign = t_stick_Nm > 0.0 ? 1 : -1;
}

}  // namespace

// The model bound to the modes and inputs its Plant holds, as the integrator's ODE. It keeps the
// state whose value or derivative was non-finite in the last failed right-hand side (−1: none),
// so that an error can name the component.
class PlantOde final : public OdeSystem {
 public:
  PlantOde(const PlantModel& model, const PlantModes& modes, const PlantInputs& inputs)
      : model_(model), modes_(modes), inputs_(inputs) {}
  int rhs(double /*t*/, const double* x, double* xdot) override {
    const int nonfinite = model_.rhs(modes_, inputs_, x, xdot);
    if (nonfinite < 0) return 0;
    nonfinite_index = nonfinite;
    return 1;  // recoverable: the integrator retries with a smaller step
  }
  void roots(double /*t*/, const double* x, double* g) override { model_.roots(modes_, inputs_, x, g); }
  std::vector<unsigned char> jacobian_structure() const override { return PlantModel::jacobian_structure(); }

  int nonfinite_index = -1;

 private:
  const PlantModel& model_;
  const PlantModes& modes_;
  const PlantInputs& inputs_;
};

OperatingPoint OperatingPoint::first_gear_driving(double engine_speed_rpm) {
  OperatingPoint op;
  op.gear = 1;
  op.engine_speed_rpm = engine_speed_rpm;
  op.clutch_closed = true;
  return op;
}

OperatingPoint OperatingPoint::neutral_idle_standstill() {
  OperatingPoint op;
  op.gear = 0;
  op.engine_speed_rpm = 600.0;
  op.clutch_closed = true;
  op.vehicle_speed_m_s = 0.0;
  return op;
}

Plant::Plant(const PlantParams& params, const OperatingPoint& op)
    : model_(std::make_unique<PlantModel>(params)), ode_(std::make_unique<PlantOde>(*model_, modes_, inputs_)) {
  if (op.gear < kReverseGear || op.gear > 5) throw std::invalid_argument("OperatingPoint.gear must be -1..5");
  if (!std::isfinite(op.engine_speed_rpm) || op.engine_speed_rpm < 0.0 || !std::isfinite(op.input_shaft_speed_rpm) ||
      !std::isfinite(op.vehicle_speed_m_s)) {
    throw std::invalid_argument("OperatingPoint speeds must be finite and the engine speed non-negative");
  }
  if (!std::isfinite(op.accumulator_pressure_bar) || op.accumulator_pressure_bar < 0.0 ||
      op.accumulator_pressure_bar > 100.0) {
    throw std::invalid_argument("OperatingPoint.accumulator_pressure_bar must be 0..100");
  }
  const PlantParams& p = model_->params;
  PlantModes& m = modes_;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kStateCount);

  x[kSupplyPressure] = op.accumulator_pressure_bar * 1e5;
  m.pump = op.pump_on ? PumpMode::On : PumpMode::Off;
  // De-energized PCVs: plunger on its rest stop, output chamber vented.
  x[kPcv1Position] = p.pcv1.stops.lower_m;
  x[kPcv2Position] = p.pcv2.stops.lower_m;
  m.pcv1_stop = StopMode::AtLower;
  m.pcv2_stop = StopMode::AtLower;

  // Gate and sleeve.
  m.gate = gate_of_gear(op.gear);
  const bool sv1 = m.gate == Gate::G34 || m.gate == Gate::GR;
  const bool sv2 = m.gate == Gate::G34 || m.gate == Gate::G5;
  x[kSv1] = sv1 ? 1.0 : 0.0;
  x[kSv2] = sv2 ? 1.0 : 0.0;
  x[kGatePosition] = p.gate.gate_position_m[static_cast<std::size_t>(m.gate)];
  inputs_.sv1_on = sv1;
  inputs_.sv2_on = sv2;
  if (op.gear != 0) {
    m.sleeve.side = side_of_gear(op.gear);
    m.sleeve.stage = SyncStage::Engaged;
    m.sleeve.held = true;
    x[kSleeveTravel] = static_cast<double>(m.sleeve.side) * p.gearbox.travel.end_stop_m;
  }

  // Clutch: closed = piston on its rest stop; open = held open by the valve in its middle position.
  const double w_engine = op.engine_speed_rpm / kRpmPerRadS;
  double w_input = w_engine;
  if (op.clutch_closed) {
    m.clutch_piston_stop = StopMode::AtLower;
    m.driveline.clutch = ClutchMode::Stuck;
  } else {
    constexpr double kOpenReleaseTravel_m = 8.0e-3;
    const double piston = kOpenReleaseTravel_m / p.clutch_actuator.fork_ratio;
    x[kClutchPistonPosition] = piston;
    x[kClutchPressure] = p.clutch_actuator.fork_ratio * release_force_N(p.clutch, kOpenReleaseTravel_m) /
                         p.clutch_actuator.piston_area_m2;
    x[kClutchValveCurrent] = p.clutch_actuator.null_current_A;
    m.clutch_piston_stop = StopMode::Free;
    m.driveline.clutch = ClutchMode::Slipping;
    w_input = op.input_shaft_speed_rpm / kRpmPerRadS;
    m.driveline.slip_sign = w_engine >= w_input ? 1 : -1;
  }
  x[kEngineSpeed] = w_engine;
  x[kFlywheelSpeed] = w_engine;
  x[kDiscSpeed] = w_input;
  x[kInputSpeed] = w_input;
  const double r = p.driveline.vehicle.tyre_dynamic_radius_m;
  const double i0 = p.gearbox.final_drive_ratio;
  if (op.gear != 0) {
    x[kOutputSpeed] = w_input / gear_ratio(p.gearbox, op.gear);
    x[kWheelSpeed] = x[kOutputSpeed] / i0;
    x[kVehicleSpeed] = x[kWheelSpeed] * r;
  } else {
    x[kVehicleSpeed] = op.vehicle_speed_m_s;
    x[kWheelSpeed] = op.vehicle_speed_m_s / r;
    x[kOutputSpeed] = x[kWheelSpeed] * i0;
  }
  m.driveline.output_speed_held = op.output_speed_held;
  m.driveline.engaged_gear = op.gear;

  // A clutch whose plate is lifted off starts Open: no slip direction to track.
  if (m.driveline.clutch == ClutchMode::Slipping &&
      model_->evaluate(modes_, inputs_, x.data()).clutch_lift_off_m > 0.0) {
    m.driveline.clutch = ClutchMode::Open;
  }

  IntegratorOptions options;
  options.relative_tolerance = p.solver.relative_tolerance;
  options.absolute_tolerance = p.solver.absolute_tolerance_scale * PlantModel::absolute_tolerances();
  options.root_count = kRootCount;
  options.delta_gamma_max_lsetup = p.solver.delta_gamma_max_lsetup;
  options.max_order = p.solver.max_order;
  options.jacobian_eval_frequency = p.solver.jacobian_eval_frequency;
  options.lsetup_frequency = p.solver.lsetup_frequency;
  options.nonlinear_convergence_coefficient = p.solver.nonlinear_convergence_coefficient;
  options.method = p.solver.method;
  options.dirk_table = p.solver.dirk_table;
  integrator_ = std::make_unique<SundialsIntegrator>(*ode_, x, 0.0, options);
  needs_reinit_ = false;
  t_ = 0.0;
  const PlantEvaluation e = model_->evaluate(modes_, inputs_, x.data());
  seat_ = seat_filter_steady_state(p.seat, e.d_driveline.vehicle_speed_m_s, kStep_s);
  update_outputs();
}

Plant::~Plant() = default;

double Plant::time_s() const { return t_; }
SolverStats Plant::solver_stats() const { return integrator_->stats(); }
const PlantParams& Plant::params() const { return model_->params; }
const PlantModes& Plant::modes() const { return modes_; }

double Plant::driveline_energy_J() const {
  const Eigen::VectorXd x = integrator_->state();
  const PlantEvaluation e = model_->evaluate(modes_, inputs_, x.data());
  return plant::driveline_energy_J(model_->params.driveline, e.driveline_modes, e.driveline);
}

AdvanceResult Plant::advance(const PlantInputs& inputs, double dt_s) {
  // CVODE calls that cannot fail in normal use (re-initialization) throw from the wrapper; even
  // those end as an error value here, never as an exception out of advance().
  try {
    return advance_unchecked(inputs, dt_s);
  } catch (const std::exception& e) {
    failed_ = true;
    last_error_ = PlantError{t_, "solver setup", 0, e.what()};
    return AdvanceResult(last_error_);
  }
}

AdvanceResult Plant::advance_unchecked(const PlantInputs& inputs, double dt_s) {
  if (failed_) {
    PlantError err = last_error_;
    err.message = "plant failed earlier (" + last_error_.message + "); restore a snapshot first";
    return AdvanceResult(err);
  }
  const std::string problem = check_inputs(inputs, dt_s, model_->params.solver.max_advance_s);
  if (!problem.empty()) return AdvanceResult(PlantError{t_, "inputs", 0, problem});

  if (needs_reinit_ || !same_inputs(inputs, inputs_)) {
    inputs_ = inputs;
    if (needs_reinit_ || model_->params.solver.input_change == SolverParams::InputChange::Reinitialize) {
      integrator_->reinit(t_, Eigen::VectorXd(integrator_->state()));
    }
    needs_reinit_ = false;
  }
  const double t_end = t_ + dt_s;
  int events = 0;
  ode_->nonfinite_index = -1;
  for (;;) {
    const IntegratorStep step = integrator_->advance_to(t_end);
    if (step.kind == IntegratorStep::Kind::Failure) {
      // A non-finite right-hand side names its component; otherwise the largest local error does.
      const int index = ode_->nonfinite_index >= 0 ? ode_->nonfinite_index : integrator_->largest_error_index();
      failed_ = true;
      last_error_ = PlantError{step.t_s, PlantModel::component_of_state(index), step.solver_flag, step.message};
      return AdvanceResult(last_error_);
    }
    if (step.kind == IntegratorStep::Kind::ReachedStop) break;
    integrator_->note_root();
    if (++events > model_->params.solver.max_events_per_advance) {
      failed_ = true;
      last_error_ = PlantError{step.t_s, "mode logic", 0,
                               "more than " + std::to_string(model_->params.solver.max_events_per_advance) +
                                   " mode changes in one advance (chattering)"};
      return AdvanceResult(last_error_);
    }
    handle_roots();
  }
  t_ = t_end;
  const Eigen::VectorXd x = integrator_->state();
  for (int i = 0; i < kStateCount; ++i) {
    if (!std::isfinite(x[i])) {
      failed_ = true;
      last_error_ = PlantError{t_, PlantModel::component_of_state(i), 0, "state became non-finite"};
      return AdvanceResult(last_error_);
    }
  }
  const PlantEvaluation e = model_->evaluate(modes_, inputs_, x.data());
  seat_filter_step(model_->params.seat, seat_, e.d_driveline.vehicle_speed_m_s, dt_s);
  update_outputs();
  return AdvanceResult(outputs_);
}

void Plant::handle_roots() {
  const PlantParams& p = model_->params;
  PlantModes& m = modes_;
  Eigen::VectorXd x = integrator_->state();
  const double t = integrator_->time_s();
  const PlantEvaluation e = model_->evaluate(modes_, inputs_, x.data());
  const std::vector<int>& fired = integrator_->roots_found();
  bool changed = false;
  const auto stop_event = [&](const EndStops& stops, StopMode& mode, int index, double force, int pos, int vel) {
    // Every stop root is positive while its mode holds: only a falling crossing is an event.
    if (fired[static_cast<std::size_t>(index)] >= 0) return;
    const int which = index == kRootPcv1Lower || index == kRootPcv2Lower || index == kRootPistonLower ? 0 : 1;
    const EndStopTransition tr = end_stop_transition(stops, mode, which, force);
    if (tr.impact) {
      x[pos] = tr.impact_position_m;
      x[vel] = 0.0;
    }
    mode = tr.mode;
    changed = true;
  };
  for (int i = 0; i < kRootCount; ++i) {
    const int dir = fired[static_cast<std::size_t>(i)];
    if (dir == 0) continue;
    switch (i) {
      case kRootPump:
        if (dir < 0) {
          m.pump = pump_mode_after_root(m.pump);
          changed = true;
        }
        break;
      case kRootPcv1Lower:
      case kRootPcv1Upper:
        stop_event(p.pcv1.stops, m.pcv1_stop, i, e.pcv1_net_force_N, kPcv1Position, kPcv1Velocity);
        break;
      case kRootPcv2Lower:
      case kRootPcv2Upper:
        stop_event(p.pcv2.stops, m.pcv2_stop, i, e.pcv2_net_force_N, kPcv2Position, kPcv2Velocity);
        break;
      case kRootPistonLower:
      case kRootPistonUpper:
        stop_event(p.clutch_actuator.stops, m.clutch_piston_stop, i, e.piston_net_force_N, kClutchPistonPosition,
                   kClutchPistonVelocity);
        break;
      case kRootSleeve0:
      case kRootSleeve1:
      case kRootSleeve2: {
        const SleeveTransition tr =
            sleeve_stage_transition(p.gearbox.travel, m.sleeve, e.sleeve_context, i - kRootSleeve0, dir);
        const bool was_free = m.sleeve.stage == SyncStage::Free;
        if (tr.impact) {
          x[kSleeveTravel] = tr.set_travel_m;
          x[kSleeveVelocity] = 0.0;
        }
        if (tr.engaged_now) x[kMainTwist] = 0.0;
        m.sleeve = tr.mode;
        // The finger can change gates only in neutral.
        if (!was_free && m.sleeve.stage == SyncStage::Free) m.gate = nearest_gate(p.gate, x[kGatePosition]);
        changed = true;
        break;
      }
      case kRootClutch: {
        if (dir > 0) break;
        const double t_stick = e.clutch_stick_torque_Nm;
        // Margin: a clutch that could only just hold would slip again at once (and a root
        // function starting at zero would hide that from CVODE).
        const bool can_hold = std::abs(t_stick) < 0.999 * e.clutch_capacity_Nm;
        const double slip_rad_s = x[kFlywheelSpeed] - x[kDiscSpeed];
        switch (m.driveline.clutch) {
          case ClutchMode::Slipping:
            if (can_hold) {
              stick_clutch(p.driveline, x, m.driveline);  // speeds met and the clutch can hold
            } else {
              const int slip_sign_before = m.driveline.slip_sign;
              slip_clutch(m.driveline, t_stick, e.clutch_lift_off_m);
              // Slipping on the way it came: the torque to stick points where the slip came from,
              // so the slip grows again and the speeds met only within the integration error.
              // Left there, the slip root would sit on zero and fire again at once. Join the
              // speeds: the root starts at its offset and the slip grows from zero.
              if (m.driveline.clutch == ClutchMode::Slipping && m.driveline.slip_sign == slip_sign_before) {
                join_clutch_speeds(p.driveline, x);
              }
            }
            break;
          case ClutchMode::Stuck:
            slip_clutch(m.driveline, t_stick, e.clutch_lift_off_m);
            break;
          case ClutchMode::Open: {
            // The plate touches again: it slips the way the speeds differ, or holds at once if
            // they are equal (within the slip root's offset) and it can.
            if (std::abs(slip_rad_s) <= kClutchSlipRootOffset_rad_s && can_hold) {
              stick_clutch(p.driveline, x, m.driveline);
            } else {
              m.driveline.clutch = ClutchMode::Slipping;
              m.driveline.slip_sign = std::abs(slip_rad_s) > kClutchSlipRootOffset_rad_s ? (slip_rad_s > 0.0 ? 1 : -1)
                                                                                         : (t_stick > 0.0 ? 1 : -1);
            }
            break;
          }
        }
        changed = true;
        break;
      }
      case kRootClutchOpen:
        if (dir < 0 && m.driveline.clutch == ClutchMode::Slipping) {
          m.driveline.clutch = ClutchMode::Open;
          changed = true;
        }
        break;
      case kRootGate0:
      case kRootGate1:
      case kRootGate2:
        if (m.sleeve.stage == SyncStage::Free) {
          // The root lies on the midpoint between two gates, where nearest_gate() is a tie (and
          // CVODE may leave the cylinder a rounding error short of it): the new gate is the one
          // the cylinder crosses towards (dir = sign of its velocity), 1 um past the midpoint.
          constexpr double kPastMidpoint_m = 1e-6;
          m.gate = nearest_gate(p.gate, x[kGatePosition] + static_cast<double>(dir) * kPastMidpoint_m);
          changed = true;
        }
        break;
      default:
        break;
    }
  }
  if (changed) integrator_->reinit(t, x);
}

PlantSnapshot Plant::snapshot() const {
  PlantSnapshot s;
  s.time_s = t_;
  s.x = integrator_->state();
  s.modes = modes_;
  s.inputs = inputs_;
  s.seat = seat_;
  s.outputs = outputs_;
  s.failed = failed_;
  return s;
}

void Plant::restore(const PlantSnapshot& s) {
  if (s.x.size() != kStateCount) throw std::invalid_argument("PlantSnapshot does not belong to this plant");
  t_ = s.time_s;
  modes_ = s.modes;
  inputs_ = s.inputs;
  seat_ = s.seat;
  outputs_ = s.outputs;
  failed_ = s.failed;
  integrator_->reinit(t_, s.x);
  needs_reinit_ = false;
}

void Plant::update_outputs() {
  const PlantParams& p = model_->params;
  const Eigen::VectorXd x = integrator_->state();
  const PlantEvaluation e = model_->evaluate(modes_, inputs_, x.data());
  PlantOutputs& o = outputs_;
  o.time_s = t_;
  o.accumulator_pressure_bar = e.supply_pressure_Pa * kBarPerPa;
  o.pump_on = modes_.pump == PumpMode::On;
  o.pcv1_current_A = e.pcv1.current_A;
  o.pcv2_current_A = e.pcv2.current_A;
  o.clutch_valve_current_A = e.clutch_actuator.current_A;
  o.pcv1_pressure_bar = e.pcv1.output_pressure_Pa * kBarPerPa;
  o.pcv2_pressure_bar = e.pcv2.output_pressure_Pa * kBarPerPa;
  o.clutch_pressure_bar = e.clutch_actuator.pressure_Pa * kBarPerPa;
  o.gear_position_mm = p.shift.sensor_neutral_mm + 1e3 * e.sleeve_travel_m;
  o.gate_position_mm = 1e3 * e.gate.position_m;
  o.shift_force_N = e.shift_force_N;
  o.engaged_gear = e.driveline_modes.engaged_gear;
  o.active_sync_stage = modes_.sleeve.stage;
  const int side_gear = e.sleeve_context.gear;
  o.sync_speed_difference_rad_s =
      side_gear != 0 ? sync_speed_difference_rad_s(synchronizer_of_gear(p.gearbox, side_gear), e.side_gear_ratio,
                                                   e.driveline.input_speed_rad_s, e.driveline.output_speed_rad_s)
                     : 0.0;
  o.sync_friction_torque_Nm = e.sync_friction_torque_Nm;
  o.clutch_position_mm = 1e3 * e.release_travel_m;
  o.clutch_capacity_Nm = e.clutch_capacity_Nm;
  o.clutch_slipping = modes_.driveline.clutch != ClutchMode::Stuck;
  o.engine_speed_rpm = e.driveline.engine_speed_rad_s * kRpmPerRadS;
  o.engine_torque_Nm = e.engine_torque_Nm;
  o.input_shaft_speed_rpm = e.driveline.input_speed_rad_s * kRpmPerRadS;
  o.output_shaft_speed_rpm = e.driveline.output_speed_rad_s * kRpmPerRadS;
  o.wheel_speed_rpm = e.driveline.wheel_speed_rad_s * kRpmPerRadS;
  o.vehicle_speed_m_s = e.driveline.vehicle_speed_m_s;
  o.vehicle_accel_m_s2 = e.d_driveline.vehicle_speed_m_s;
  o.seat_accel_m_s2 = seat_.output_m_s2;
}

}  // namespace amtcal::plant
