#include "plant_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

namespace amtcal::plant {

namespace {

// Midpoints between neighbouring gate positions (the gate changes when the rocker crosses one).
std::array<double, 3> gate_midpoints(const GateSelectionParams& p) {
  std::array<double, 4> sorted = p.gate_position_m;
  std::sort(sorted.begin(), sorted.end());
  return {0.5 * (sorted[0] + sorted[1]), 0.5 * (sorted[1] + sorted[2]), 0.5 * (sorted[2] + sorted[3])};
}

}  // namespace

const ClutchCharacteristic::Forces& PlantModel::clutch_forces_at(double contact_travel_m) const {
  // The piston rests on a stop for most of a shift (clutch held open or closed): the same travel
  // every evaluation, and eq. 2.18's lift solve is the dearest part of the right-hand side.
  if (!(contact_travel_m == clutch_cache_travel_m_)) {
    clutch_cache_forces_ = clutch.forces(contact_travel_m);
    clutch_cache_travel_m_ = contact_travel_m;
  }
  return clutch_cache_forces_;
}

int PlantModel::side_gear(const PlantModes& modes) { return gear_in_gate(modes.gate, modes.sleeve.side); }

PlantEvaluation PlantModel::evaluate(const PlantModes& modes, const PlantInputs& inputs, const double* x,
                                     Need need) const {
  const PlantParams& p = params;
  PlantEvaluation e;
  // The event functions need positions, speeds and the forces and torques that decide a mode
  // change, not the derivatives: CVODE calls them after every step and during every root search.
  const bool full = need == Need::Everything;
  const bool clutch_stuck = modes.driveline.clutch == ClutchMode::Stuck;
  e.supply_pressure_Pa = x[kSupplyPressure];

  // Shift-cylinder chambers are the PCV output chambers (eq. 2.12 form).
  e.sleeve_travel_m = x[kSleeveTravel];
  e.sleeve_velocity_m_s = x[kSleeveVelocity];
  const double sleeve_rate = modes.sleeve.held ? 0.0 : e.sleeve_velocity_m_s;
  e.pcv1 = {x[kPcv1Current], x[kPcv1Position], x[kPcv1Velocity], x[kPcv1Pressure]};
  e.pcv2 = {x[kPcv2Current], x[kPcv2Position], x[kPcv2Velocity], x[kPcv2Pressure]};
  e.pcv1_in = {inputs.pcv1_voltage_V, e.supply_pressure_Pa, 0.0, pcv1_chamber_volume_m3(p.shift, e.sleeve_travel_m),
               p.shift.piston_area_m2 * sleeve_rate};
  e.pcv2_in = {inputs.pcv2_voltage_V, e.supply_pressure_Pa, 0.0, pcv2_chamber_volume_m3(p.shift, e.sleeve_travel_m),
               -p.shift.piston_area_m2 * sleeve_rate};
  // The stop events of a free plunger depend on its position only.
  if (full || modes.pcv1_stop != StopMode::Free) e.pcv1_net_force_N = pcv_net_force_N(p.pcv1, e.pcv1, e.pcv1_in);
  if (full || modes.pcv2_stop != StopMode::Free) e.pcv2_net_force_N = pcv_net_force_N(p.pcv2, e.pcv2, e.pcv2_in);
  if (full) {
    // Force and flows once per evaluation (the derivative needs both, the outputs and the supply too).
    e.pcv1_flows = pcv_flows(p.pcv1, e.pcv1, e.pcv1_in);
    e.pcv2_flows = pcv_flows(p.pcv2, e.pcv2, e.pcv2_in);
    e.d_pcv1 = pcv_derivative(p.pcv1, modes.pcv1_stop, e.pcv1, e.pcv1_in, e.pcv1_net_force_N, e.pcv1_flows);
    e.d_pcv2 = pcv_derivative(p.pcv2, modes.pcv2_stop, e.pcv2, e.pcv2_in, e.pcv2_net_force_N, e.pcv2_flows);
  }

  // Gate selection.
  e.gate = {x[kSv1], x[kSv2], x[kGatePosition]};
  if (full) {
    e.d_gate =
        gate_selection_derivative(p.gate, e.gate, inputs.sv1_on, inputs.sv2_on, modes.sleeve.stage == SyncStage::Free);
  }

  // Driveline state (needed for the synchronizer's speed difference).
  e.driveline = {x[kEngineSpeed],    x[kCrankTwist], x[kFlywheelSpeed], x[kDiscSpeed],
                 x[kDamperTwist],    x[kInputSpeed], x[kMainTwist],     x[kOutputSpeed],
                 x[kSecondaryTwist], x[kWheelSpeed], x[kTyreTwist],     x[kVehicleSpeed]};

  // Sleeve and synchronizer (eq. 2.6-2.9, 3.4).
  const int gear = side_gear(modes);
  e.side_gear_ratio = gear != 0 ? gear_ratio(p.gearbox, gear) : 1.0;
  const double applied = sleeve_applied_force_N(p.shift, e.pcv1.output_pressure_Pa, e.pcv2.output_pressure_Pa,
                                                e.sleeve_travel_m, e.sleeve_velocity_m_s);
  e.sleeve_context = {
      e.sleeve_travel_m, applied,
      sync_slip_at_input_rad_s(e.side_gear_ratio, e.driveline.input_speed_rad_s, e.driveline.output_speed_rad_s), gear};
  const bool locking = modes.sleeve.stage == SyncStage::Locking && gear != 0;
  double contact = 0.0;  // ring contact force on the sleeve while locking (pushes it back)
  if (locking) {
    e.sleeve_context.ring_contact_force_N =
        ring_contact_force_N(p.gearbox.travel, modes.sleeve, e.sleeve_travel_m, e.sleeve_velocity_m_s);
    contact = std::max(0.0, e.sleeve_context.ring_contact_force_N);
    e.shift_force_N = contact;
  } else if (modes.sleeve.held) {
    e.shift_force_N = std::max(0.0, sleeve_pressing_force_N(modes.sleeve, e.sleeve_context));
  }
  e.d_sleeve_travel = sleeve_rate;
  e.d_sleeve_velocity =
      modes.sleeve.held ? 0.0 : (applied - static_cast<double>(modes.sleeve.side) * contact) / p.shift.moving_mass_kg;
  double sync_input_torque = 0.0;
  if (locking) {
    const SynchronizerParams& sync = synchronizer_of_gear(p.gearbox, gear);
    const double to_input = sync_torque_to_input_factor(sync, e.side_gear_ratio);
    e.sync_friction_torque_Nm = sync_friction_torque_Nm(sync, e.shift_force_N);
    e.sleeve_context.cone_capacity_Nm = e.sync_friction_torque_Nm * to_input;
    e.sleeve_context.indexing_torque_Nm = sync_indexing_torque_Nm(sync, e.shift_force_N) * to_input;
    // Slipping cone: the torque opposes the slip and drives delta omega towards zero (eq. 4.1/4.2).
    sync_input_torque = static_cast<double>(modes.sleeve.lock_sign) * e.sleeve_context.cone_capacity_Nm;
  }

  // Clutch actuator and clutch.
  e.clutch_actuator = {x[kClutchValveCurrent], x[kClutchPistonPosition], x[kClutchPistonVelocity], x[kClutchPressure]};
  e.release_travel_m = clutch_release_travel_m(p.clutch_actuator, e.clutch_actuator.piston_position_m);
  e.clutch_lift_off_m = e.release_travel_m - clutch.kiss_point_travel_m();
  // Events: the piston's stop release needs its net force, the stuck clutch its capacity.
  if (full || clutch_stuck || modes.clutch_piston_stop != StopMode::Free) {
    const ClutchCharacteristic::Forces clutch_forces =
        clutch_forces_at(clutch_contact_travel_m(p.clutch_actuator, e.clutch_actuator.piston_position_m));
    e.clutch_actuator_in = {inputs.clutch_valve_voltage_V, e.supply_pressure_Pa, 0.0, clutch_forces.release_N};
    if (full) {
      e.d_clutch_actuator = clutch_actuator_derivative(p.clutch_actuator, modes.clutch_piston_stop, e.clutch_actuator,
                                                       e.clutch_actuator_in);
    }
    e.piston_net_force_N = clutch_piston_net_force_N(p.clutch_actuator, e.clutch_actuator, e.clutch_actuator_in);
    e.clutch_capacity_Nm = clutch.capacity_Nm(clutch_forces.clamp_N);
  }

  // Engine and driveline.
  if (full || clutch_stuck) {
    e.engine_torque_Nm =
        delivered_engine_torque_Nm(p.driveline, inputs.accelerator_pedal_pct, inputs.torque_intervention_active,
                                   inputs.engine_torque_request_Nm, e.driveline.engine_speed_rad_s);
  }
  e.driveline_modes = modes.driveline;
  e.driveline_modes.engaged_gear = modes.sleeve.stage == SyncStage::Engaged ? gear : 0;
  e.driveline_in.engine_torque_Nm = e.engine_torque_Nm;
  e.driveline_in.clutch_capacity_Nm = e.clutch_capacity_Nm;
  e.driveline_in.sync_input_torque_Nm = sync_input_torque;
  e.driveline_in.sync_stuck = locking && modes.sleeve.cone_stuck;
  e.driveline_in.sync_gear_ratio = e.side_gear_ratio;
  e.driveline_in.engaged_ratio = e.driveline_modes.engaged_gear != 0 ? e.side_gear_ratio : 0.0;
  e.driveline_in.final_drive_ratio = p.gearbox.final_drive_ratio;
  e.driveline_in.brake_pedal_pct = inputs.brake_pedal_pct;
  e.driveline_in.road_grade_rad = inputs.road_grade_rad;
  if (full) e.d_driveline = driveline_derivative(p.driveline, e.driveline_modes, e.driveline, e.driveline_in);
  // The torque the cone would need to hold delta omega: only the locking stage uses it.
  if (locking) {
    e.sleeve_context.stick_torque_Nm =
        sync_stick_torque_Nm(p.driveline, e.driveline_modes, e.driveline, e.driveline_in);
  }
  if (e.driveline_in.sync_stuck) {
    // Reported friction torque while stuck: what the cone actually transmits (at the cone).
    e.sync_friction_torque_Nm = std::abs(e.sleeve_context.stick_torque_Nm) /
                                sync_torque_to_input_factor(synchronizer_of_gear(p.gearbox, gear), e.side_gear_ratio);
  }
  if (full || clutch_stuck) e.clutch_stick_torque_Nm = clutch_stick_torque_Nm(p.driveline, e.driveline, e.driveline_in);
  if (!full) return e;

  // Hydraulic supply: everything the valves take.
  e.valve_draw_m3_s = e.pcv1_flows.from_supply_m3_s + e.pcv2_flows.from_supply_m3_s +
                      clutch_valve_supply_draw_m3_s(p.clutch_actuator, e.clutch_actuator, e.clutch_actuator_in) +
                      gate_cylinder_flow_m3_s(p.gate, e.d_gate.position_m);
  e.d_supply_pressure = supply_pressure_rate_Pa_s(p.supply, modes.pump, e.supply_pressure_Pa, {e.valve_draw_m3_s});
  return e;
}

int PlantModel::rhs(const PlantModes& modes, const PlantInputs& inputs, const double* x, double* xdot) const {
  for (int i = 0; i < kStateCount; ++i) {
    if (!std::isfinite(x[i])) return i;
  }
  const PlantEvaluation e = evaluate(modes, inputs, x);
  xdot[kSupplyPressure] = e.d_supply_pressure;
  xdot[kPcv1Current] = e.d_pcv1.current_A;
  xdot[kPcv1Position] = e.d_pcv1.position_m;
  xdot[kPcv1Velocity] = e.d_pcv1.velocity_m_s;
  xdot[kPcv1Pressure] = e.d_pcv1.output_pressure_Pa;
  xdot[kPcv2Current] = e.d_pcv2.current_A;
  xdot[kPcv2Position] = e.d_pcv2.position_m;
  xdot[kPcv2Velocity] = e.d_pcv2.velocity_m_s;
  xdot[kPcv2Pressure] = e.d_pcv2.output_pressure_Pa;
  xdot[kSv1] = e.d_gate.sv1;
  xdot[kSv2] = e.d_gate.sv2;
  xdot[kGatePosition] = e.d_gate.position_m;
  xdot[kSleeveTravel] = e.d_sleeve_travel;
  xdot[kSleeveVelocity] = e.d_sleeve_velocity;
  xdot[kClutchValveCurrent] = e.d_clutch_actuator.current_A;
  xdot[kClutchPistonPosition] = e.d_clutch_actuator.piston_position_m;
  xdot[kClutchPistonVelocity] = e.d_clutch_actuator.piston_velocity_m_s;
  xdot[kClutchPressure] = e.d_clutch_actuator.pressure_Pa;
  xdot[kEngineSpeed] = e.d_driveline.engine_speed_rad_s;
  xdot[kCrankTwist] = e.d_driveline.crank_twist_rad;
  xdot[kFlywheelSpeed] = e.d_driveline.flywheel_speed_rad_s;
  xdot[kDiscSpeed] = e.d_driveline.disc_speed_rad_s;
  xdot[kDamperTwist] = e.d_driveline.damper_twist_rad;
  xdot[kInputSpeed] = e.d_driveline.input_speed_rad_s;
  xdot[kMainTwist] = e.d_driveline.main_twist_rad;
  xdot[kOutputSpeed] = e.d_driveline.output_speed_rad_s;
  xdot[kSecondaryTwist] = e.d_driveline.secondary_twist_rad;
  xdot[kWheelSpeed] = e.d_driveline.wheel_speed_rad_s;
  xdot[kTyreTwist] = e.d_driveline.tyre_twist_rad;
  xdot[kVehicleSpeed] = e.d_driveline.vehicle_speed_m_s;
  for (int i = 0; i < kStateCount; ++i) {
    if (!std::isfinite(xdot[i])) return i;
  }
  return -1;
}

void PlantModel::roots(const PlantModes& modes, const PlantInputs& inputs, const double* x, double* g) const {
  const PlantEvaluation e = evaluate(modes, inputs, x, Need::EventFunctions);
  g[kRootPump] = pump_switch_root(params.supply, modes.pump, e.supply_pressure_Pa);
  end_stop_roots(params.pcv1.stops, modes.pcv1_stop, e.pcv1.position_m, e.pcv1_net_force_N, &g[kRootPcv1Lower]);
  end_stop_roots(params.pcv2.stops, modes.pcv2_stop, e.pcv2.position_m, e.pcv2_net_force_N, &g[kRootPcv2Lower]);
  sleeve_stage_roots(params.gearbox.travel, modes.sleeve, e.sleeve_context, &g[kRootSleeve0]);
  end_stop_roots(params.clutch_actuator.stops, modes.clutch_piston_stop, e.clutch_actuator.piston_position_m,
                 e.piston_net_force_N, &g[kRootPistonLower]);
  g[kRootClutchOpen] = 1.0;
  switch (modes.driveline.clutch) {
    case ClutchMode::Slipping: {
      g[kRootClutch] = static_cast<double>(modes.driveline.slip_sign) *
                           (e.driveline.flywheel_speed_rad_s - e.driveline.disc_speed_rad_s) +
                       kClutchSlipRootOffset_rad_s;
      g[kRootClutchOpen] = kClutchOpenHysteresis_m - e.clutch_lift_off_m;  // the plate lifts off
      break;
    }
    case ClutchMode::Stuck:
      g[kRootClutch] = e.clutch_capacity_Nm - std::abs(e.clutch_stick_torque_Nm);
      break;
    case ClutchMode::Open:
      g[kRootClutch] = e.clutch_lift_off_m;  // the plate touches again at the kiss point
      break;
  }
  const std::array<double, 3> mid = gate_midpoints(params.gate);
  for (int k = 0; k < 3; ++k) g[kRootGate0 + k] = e.gate.position_m - mid[static_cast<std::size_t>(k)];
}

// Which state each derivative can read, in any mode (the couplings of evaluate()):
// - the supply: its pressure, the PCV and clutch-valve metering (plunger positions, chamber and
//   clutch pressures, clutch-valve current) and the gate cylinder (switch valves, rocker);
// - a PCV: its own states, the supply pressure and the sleeve (chamber volume and rate);
// - the switch valves and the gate rocker: only themselves;
// - the sleeve: both PCVs (chamber pressures) and itself;
// - the clutch actuator: itself and the supply;
// - the driveline: its chain of neighbours (each inertia reads the springs at its sides), the
//   clutch piston (capacity) on the flywheel and disc, the sleeve (ring contact force -> cone
//   torque while locking) on the input and output shafts; a stuck cone couples every shaft
//   torque into both. No hydraulic derivative reads a driveline state: the synchronizer's speed
//   difference enters only the event functions.
// The integrator checks this against a dense Jacobian after every re-initialization and
// computes dense Jacobians while it does not hold.
std::vector<unsigned char> PlantModel::jacobian_structure() {
  constexpr auto n = static_cast<std::size_t>(kStateCount);
  std::vector<unsigned char> s(n * n, 0);
  const auto depends = [&s](int row, std::initializer_list<int> cols) {
    for (int c : cols) s[static_cast<std::size_t>(c) * n + static_cast<std::size_t>(row)] = 1;
  };
  const auto depends_on_range = [&s](int row, int first_col, int last_col) {
    for (int c = first_col; c <= last_col; ++c) s[static_cast<std::size_t>(c) * n + static_cast<std::size_t>(row)] = 1;
  };
  depends(kSupplyPressure, {kSupplyPressure, kPcv1Position, kPcv1Pressure, kPcv2Position, kPcv2Pressure, kSv1, kSv2,
                            kGatePosition, kClutchValveCurrent, kClutchPressure});
  for (int r = kPcv1Current; r <= kPcv1Pressure; ++r) {
    depends(r, {kSupplyPressure, kSleeveTravel, kSleeveVelocity});
    depends_on_range(r, kPcv1Current, kPcv1Pressure);
  }
  for (int r = kPcv2Current; r <= kPcv2Pressure; ++r) {
    depends(r, {kSupplyPressure, kSleeveTravel, kSleeveVelocity});
    depends_on_range(r, kPcv2Current, kPcv2Pressure);
  }
  for (int r = kSv1; r <= kGatePosition; ++r) depends_on_range(r, kSv1, kGatePosition);
  for (int r = kSleeveTravel; r <= kSleeveVelocity; ++r) {
    depends_on_range(r, kPcv1Current, kPcv2Pressure);
    depends(r, {kSleeveTravel, kSleeveVelocity});
  }
  for (int r = kClutchValveCurrent; r <= kClutchPressure; ++r) {
    depends(r, {kSupplyPressure});
    depends_on_range(r, kClutchValveCurrent, kClutchPressure);
  }
  for (int r : {kEngineSpeed, kFlywheelSpeed, kDiscSpeed}) {
    depends(r, {kClutchPistonPosition});
    depends_on_range(r, kEngineSpeed, kInputSpeed);
  }
  depends(kCrankTwist, {kEngineSpeed, kFlywheelSpeed});
  depends(kDamperTwist, {kDiscSpeed, kInputSpeed});
  for (int r : {kInputSpeed, kOutputSpeed}) {
    depends(r, {kSleeveTravel, kSleeveVelocity});
    depends_on_range(r, kDiscSpeed, kWheelSpeed);
  }
  depends(kMainTwist, {kInputSpeed, kOutputSpeed});
  depends(kSecondaryTwist, {kOutputSpeed, kWheelSpeed});
  depends(kWheelSpeed, {kOutputSpeed, kSecondaryTwist, kWheelSpeed, kTyreTwist, kVehicleSpeed});
  depends(kTyreTwist, {kWheelSpeed, kVehicleSpeed});
  depends(kVehicleSpeed, {kWheelSpeed, kTyreTwist, kVehicleSpeed});
  return s;
}

Eigen::VectorXd PlantModel::absolute_tolerances() {
  Eigen::VectorXd a(kStateCount);
  a[kSupplyPressure] = 100.0;
  for (int base : {static_cast<int>(kPcv1Current), static_cast<int>(kPcv2Current)}) {
    a[base + 0] = 1e-4;  // A
    a[base + 1] = 1e-7;  // m (plunger travel ±0.5 mm)
    a[base + 2] = 1e-4;  // m/s
    a[base + 3] = 50.0;  // Pa
  }
  a[kSv1] = 1e-4;
  a[kSv2] = 1e-4;
  a[kGatePosition] = 1e-6;
  a[kSleeveTravel] = 1e-6;
  a[kSleeveVelocity] = 1e-4;
  a[kClutchValveCurrent] = 1e-4;
  a[kClutchPistonPosition] = 1e-6;
  a[kClutchPistonVelocity] = 1e-4;
  a[kClutchPressure] = 100.0;
  for (int i = kEngineSpeed; i <= kVehicleSpeed; ++i) a[i] = 1e-3;
  a[kDamperTwist] = 1e-6;
  a[kCrankTwist] = 1e-7;  // rad: 10 N·m twist the crank by 1e-4 rad
  a[kMainTwist] = 1e-6;
  a[kSecondaryTwist] = 1e-6;
  a[kTyreTwist] = 1e-6;
  a[kVehicleSpeed] = 1e-4;
  return a;
}

const char* PlantModel::component_of_state(int index) {
  if (index == kSupplyPressure) return "hydraulic supply";
  if (index >= kPcv1Current && index <= kPcv1Pressure) return "PCV1";
  if (index >= kPcv2Current && index <= kPcv2Pressure) return "PCV2";
  if (index >= kSv1 && index <= kGatePosition) return "gate selection";
  if (index == kSleeveTravel || index == kSleeveVelocity) return "shift actuator / sleeve";
  if (index >= kClutchValveCurrent && index <= kClutchPressure) return "clutch actuator";
  if (index == kEngineSpeed || index == kCrankTwist) return "engine / crankshaft";
  if (index == kFlywheelSpeed || index == kDiscSpeed) return "flywheel / clutch";
  if (index == kDamperTwist) return "torsion damper";
  if (index >= kInputSpeed && index <= kSecondaryTwist) return "gearbox shafts";
  if (index >= kWheelSpeed && index <= kVehicleSpeed) return "wheels / vehicle";
  return "unknown";
}

}  // namespace amtcal::plant
