#include "amtcal/plant/driveline.hpp"

#include <algorithm>
#include <cmath>

namespace amtcal::plant {

namespace {
double drag_Nm(double c0, double c1, double speed, double sign_speed) {
  return (c0 + c1 * std::abs(speed)) * std::tanh(speed / sign_speed);
}
double damping(const DrivelineParams& p, double stiffness) {
  return p.losses_enabled ? p.damping_time_s * stiffness : 0.0;
}
}  // namespace

double vehicle_equivalent_mass_kg(const DrivelineParams& p) {
  const double r = p.vehicle.tyre_dynamic_radius_m;
  return p.vehicle.mass_kg + p.undriven_wheel_inertia_kg_m2 / (r * r);
}

double delivered_engine_torque_Nm(const DrivelineParams& p, double accelerator_pct, bool intervention_active,
                                  double request_Nm, double engine_speed_rad_s) {
  // The TCU's request is a torque limit (the CAN torque intervention): the ECU delivers the
  // driver's torque, or the limit where that is lower.
  if (!p.losses_enabled) {
    // Loss-free checks: no drag, the pedal share of full load, limited by the request.
    const double driver_Nm = accelerator_pct / 100.0 * engine_full_load_torque_Nm(p.engine, engine_speed_rad_s);
    return intervention_active ? std::min(request_Nm, driver_Nm) : driver_Nm;
  }
  const double driver_Nm = engine_torque_Nm(p.engine, accelerator_pct, engine_speed_rad_s);
  if (!intervention_active) return driver_Nm;
  // Between drag and full load, and never below the idle governor's minimum when the engine is
  // about to stall (assumed ECU behaviour).
  const double lower =
      engine_drag_torque_Nm(p.engine, engine_speed_rad_s) + idle_governor_torque_Nm(p.engine, engine_speed_rad_s);
  const double upper = engine_full_load_torque_Nm(p.engine, engine_speed_rad_s) *
                       engine_speed_cutoff_factor(p.engine, engine_speed_rad_s);
  return std::clamp(std::min(request_Nm, driver_Nm), lower, std::max(lower, upper));
}

double damper_torque_Nm(const DrivelineParams& p, const DrivelineState& x) {
  const double rate = x.disc_speed_rad_s - x.input_speed_rad_s;
  if (!p.losses_enabled) return torsion_damper_spring_torque_Nm(p.torsion_damper, x.damper_twist_rad);
  return torsion_damper_torque_Nm(p.torsion_damper, x.damper_twist_rad, rate);
}

double main_shaft_torque_Nm(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                            const DrivelineInputs& u) {
  if (m.engaged_gear == 0) return 0.0;
  const double rate = x.input_speed_rad_s - u.engaged_ratio * x.output_speed_rad_s;
  return p.main_shaft_stiffness_Nm_rad * x.main_twist_rad + damping(p, p.main_shaft_stiffness_Nm_rad) * rate;
}

double flywheel_inertia_kg_m2(const DrivelineParams& p) {
  return p.crankshaft_compliance ? p.engine.inertia_kg_m2 - p.crank_inertia_kg_m2 : p.engine.inertia_kg_m2;
}

double crankshaft_torque_Nm(const DrivelineParams& p, const DrivelineState& x) {
  if (!p.crankshaft_compliance) return 0.0;
  return p.crankshaft_stiffness_Nm_rad * x.crank_twist_rad +
         damping(p, p.crankshaft_stiffness_Nm_rad) * (x.engine_speed_rad_s - x.flywheel_speed_rad_s);
}

namespace {
// Torque driving the clutch's engine side: the crankshaft's, or the engine's without compliance.
double flywheel_drive_torque_Nm(const DrivelineParams& p, const DrivelineState& x, const DrivelineInputs& u) {
  return p.crankshaft_compliance ? crankshaft_torque_Nm(p, x) : u.engine_torque_Nm;
}
}  // namespace

double clutch_stick_torque_Nm(const DrivelineParams& p, const DrivelineState& x, const DrivelineInputs& u) {
  // Flywheel and disc as one body: common acceleration a, clutch torque = T_drive − J_f a.
  const double j_f = flywheel_inertia_kg_m2(p);
  const double t_drive = flywheel_drive_torque_Nm(p, x, u);
  const double a = (t_drive - damper_torque_Nm(p, x)) / (j_f + p.clutch_disc_inertia_kg_m2);
  return t_drive - j_f * a;
}

double clutch_torque_Nm(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                        const DrivelineInputs& u) {
  if (m.clutch == ClutchMode::Stuck) return clutch_stick_torque_Nm(p, x, u);
  if (m.clutch == ClutchMode::Open) return 0.0;
  return static_cast<double>(m.slip_sign) * u.clutch_capacity_Nm;  // kinetic friction at full capacity
}

namespace {
// Torques on the input and output shafts other than the synchronizer's.
struct ShaftTorques {
  double damper, main, secondary, secondary_rate, drag_in, drag_out;
  double input_other() const { return damper - main - drag_in; }  // on J_1
};

ShaftTorques shaft_torques(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                           const DrivelineInputs& u) {
  ShaftTorques t{};
  t.damper = damper_torque_Nm(p, x);
  t.main = main_shaft_torque_Nm(p, m, x, u);
  // Secondary shaft + half-shafts, referred to the wheels.
  t.secondary_rate = x.output_speed_rad_s / u.final_drive_ratio - x.wheel_speed_rad_s;
  t.secondary = p.secondary_stiffness_Nm_rad * x.secondary_twist_rad +
                damping(p, p.secondary_stiffness_Nm_rad) * t.secondary_rate;
  t.drag_in = p.losses_enabled
                  ? drag_Nm(p.input_drag_c0_Nm, p.input_drag_c1_Nm_s_rad, x.input_speed_rad_s, p.drag_sign_speed_rad_s)
                  : 0.0;
  t.drag_out = p.losses_enabled ? drag_Nm(p.output_drag_c0_Nm, p.output_drag_c1_Nm_s_rad, x.output_speed_rad_s,
                                          p.drag_sign_speed_rad_s)
                                : 0.0;
  return t;
}

double output_other(const ShaftTorques& t, const DrivelineInputs& u) {  // on J_2
  return u.engaged_ratio * t.main - t.secondary / u.final_drive_ratio - t.drag_out;
}
}  // namespace

double sync_stick_torque_Nm(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                            const DrivelineInputs& u) {
  // omega_1' = (A1 + T)/J1, omega_2' = (A2 − i T)/J2; i omega_2' = omega_1' gives T.
  const ShaftTorques t = shaft_torques(p, m, x, u);
  const double j1 = p.input_shaft_inertia_kg_m2;
  const double j2 = p.output_shaft_inertia_kg_m2;
  const double i = u.sync_gear_ratio;
  return (i * output_other(t, u) / j2 - t.input_other() / j1) / (i * i / j2 + 1.0 / j1);
}

DrivelineState driveline_derivative(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                                    const DrivelineInputs& u) {
  DrivelineState d;
  const double r = p.vehicle.tyre_dynamic_radius_m;
  const ShaftTorques shafts = shaft_torques(p, m, x, u);
  const double t_damper = shafts.damper;
  const double t_secondary = shafts.secondary;
  const double secondary_rate = shafts.secondary_rate;
  const double tyre_rate = x.wheel_speed_rad_s - x.vehicle_speed_m_s / r;
  const double t_tyre = p.tyre_stiffness_Nm_rad * x.tyre_twist_rad + damping(p, p.tyre_stiffness_Nm_rad) * tyre_rate;
  const double t_sync = u.sync_stuck ? sync_stick_torque_Nm(p, m, x, u) : u.sync_input_torque_Nm;

  // Engine, crankshaft, flywheel and clutch disc.
  const double j_f = flywheel_inertia_kg_m2(p);
  const double t_drive = flywheel_drive_torque_Nm(p, x, u);
  if (m.clutch == ClutchMode::Stuck) {
    const double a = (t_drive - t_damper) / (j_f + p.clutch_disc_inertia_kg_m2);
    d.flywheel_speed_rad_s = a;
    d.disc_speed_rad_s = a;
  } else {
    const double t_clutch = clutch_torque_Nm(p, m, x, u);
    d.flywheel_speed_rad_s = (t_drive - t_clutch) / j_f;
    d.disc_speed_rad_s = (t_clutch - t_damper) / p.clutch_disc_inertia_kg_m2;
  }
  if (p.crankshaft_compliance) {
    d.engine_speed_rad_s = (u.engine_torque_Nm - t_drive) / p.crank_inertia_kg_m2;
    d.crank_twist_rad = x.engine_speed_rad_s - x.flywheel_speed_rad_s;
  } else {
    d.engine_speed_rad_s = d.flywheel_speed_rad_s;  // one rigid body, the twist stays 0
    d.crank_twist_rad = 0.0;
  }
  d.damper_twist_rad = x.disc_speed_rad_s - x.input_speed_rad_s;

  // Input shaft: damper torque in, engaged gear and synchronizer cone torque out.
  d.input_speed_rad_s = (shafts.input_other() + t_sync) / p.input_shaft_inertia_kg_m2;
  d.main_twist_rad = m.engaged_gear != 0 ? x.input_speed_rad_s - u.engaged_ratio * x.output_speed_rad_s : 0.0;
  // Output shaft: gear torque i_k T_main, cone torque −i T_sync, secondary shaft to the final drive.
  d.output_speed_rad_s = (output_other(shafts, u) - u.sync_gear_ratio * t_sync) / p.output_shaft_inertia_kg_m2;
  d.secondary_twist_rad = secondary_rate;

  if (m.output_speed_held) {
    // Bench speed mode (§6.2.1): the load motor holds wheel and vehicle speed.
    d.wheel_speed_rad_s = 0.0;
    d.tyre_twist_rad = 0.0;
    d.vehicle_speed_m_s = 0.0;
    return d;
  }
  const double f_brake = p.brake_max_force_N * std::clamp(u.brake_pedal_pct, 0.0, 100.0) / 100.0 *
                         std::tanh(x.vehicle_speed_m_s / p.brake_sign_speed_m_s);
  const double f_road = p.losses_enabled ? road_load_N(p.vehicle, x.vehicle_speed_m_s, u.road_grade_rad)
                                         : p.vehicle.mass_kg * p.vehicle.gravity_m_s2 * std::sin(u.road_grade_rad);
  d.wheel_speed_rad_s = (t_secondary - t_tyre) / p.driven_wheel_inertia_kg_m2;
  d.tyre_twist_rad = tyre_rate;
  d.vehicle_speed_m_s = (t_tyre / r - f_road - f_brake) / vehicle_equivalent_mass_kg(p);
  return d;
}

double driveline_energy_J(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x) {
  const double j_f = flywheel_inertia_kg_m2(p);
  const double j_c = p.engine.inertia_kg_m2 - j_f;  // 0 without crank compliance
  double e = 0.5 * j_c * x.engine_speed_rad_s * x.engine_speed_rad_s +
             0.5 * j_f * x.flywheel_speed_rad_s * x.flywheel_speed_rad_s +
             0.5 * p.clutch_disc_inertia_kg_m2 * x.disc_speed_rad_s * x.disc_speed_rad_s +
             0.5 * p.input_shaft_inertia_kg_m2 * x.input_speed_rad_s * x.input_speed_rad_s +
             0.5 * p.output_shaft_inertia_kg_m2 * x.output_speed_rad_s * x.output_speed_rad_s +
             0.5 * p.driven_wheel_inertia_kg_m2 * x.wheel_speed_rad_s * x.wheel_speed_rad_s +
             0.5 * vehicle_equivalent_mass_kg(p) * x.vehicle_speed_m_s * x.vehicle_speed_m_s;
  e += torsion_damper_spring_energy_J(p.torsion_damper, x.damper_twist_rad);
  if (p.crankshaft_compliance) e += 0.5 * p.crankshaft_stiffness_Nm_rad * x.crank_twist_rad * x.crank_twist_rad;
  if (m.engaged_gear != 0) e += 0.5 * p.main_shaft_stiffness_Nm_rad * x.main_twist_rad * x.main_twist_rad;
  e += 0.5 * p.secondary_stiffness_Nm_rad * x.secondary_twist_rad * x.secondary_twist_rad;
  e += 0.5 * p.tyre_stiffness_Nm_rad * x.tyre_twist_rad * x.tyre_twist_rad;
  return e;
}

}  // namespace amtcal::plant
