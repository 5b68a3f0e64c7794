// Engine, clutch, shafts, wheels and vehicle (thesis §2.1.2 Fig. 2.18-2.19, §2.2.2, eq. 2.13,
// eq. 6.1). Rotational chain, all speeds in rad/s:
//   engine J_c (crank, rods, pistons, pulley)  --crankshaft spring-damper (twist phi_c)--
//   flywheel J_f = J_e − J_c  --clutch (capacity, stick/slip)--  clutch disc J_cd
//   --torsion damper (two-stage, Fig. 2.29)--  input (main) shaft J_1
//   --engaged gear i_k: main-shaft spring-damper (twist phi_1, carries torque only in gear)--
//   output (secondary) shaft J_2  --final drive i_0 + secondary shaft/half-shaft spring-damper
//   (phi_2, referred to the wheels)--  driven wheels J_w  --tyre spring-damper (phi_t)--  vehicle m.
// The shafts are spring-dampers between two half inertias (Fig. 2.18); each half is lumped
// into the neighbouring inertia. Synchronizer cone torques act between J_1 and J_2.
#ifndef AMTCAL_PLANT_DRIVELINE_HPP
#define AMTCAL_PLANT_DRIVELINE_HPP

#include <cstdint>

#include "amtcal/plant/engine_map.hpp"
#include "amtcal/plant/road_load.hpp"
#include "amtcal/plant/torsion_damper.hpp"

namespace amtcal::plant {

struct DrivelineParams {
  EngineParams engine;                        ///< map, idle governor and J_e = 0.11 kg·m² (SPEC §3.9)
  TorsionDamperParams torsion_damper;         ///< SPEC §3.9 two-stage damper
  VehicleParams vehicle;                      ///< Table A.9, tyre radius SPEC §3.9
  double clutch_disc_inertia_kg_m2 = 0.0035;  ///< SPEC §3.9
  /// Crankshaft compliance: the crankshaft as a spring-damper between split inertias.
  /// false: engine and flywheel are one rigid inertia J_e (the twist state stays 0).
  bool crankshaft_compliance = true;
  /// Engine side of J_e = 0.11 kg·m² (SPEC §3.9, engine + flywheel): crank, rods, pistons and
  /// pulley of a 1.4 l four-cylinder (assumed); the flywheel keeps J_e − J_c = 0.075 kg·m².
  double crank_inertia_kg_m2 = 0.035;
  /// Crankshaft torsional stiffness between the crank inertia and the flywheel (assumed; the
  /// thesis and SPEC give none): a 48 mm journal steel crank, G J_p ≈ 42 kN·m², with the throws'
  /// extra compliance ≈ 0.4 m equivalent length → 1e5 N·m/rad. Two-mass mode
  /// sqrt(k (1/J_c + 1/J_f)) = 2050 rad/s ≈ 330 Hz: in the 300-600 Hz band of the first crank
  /// torsional mode of small four-cylinder engines, 30-100 × the shuffle band (2-10 Hz).
  /// Damped like every shaft, d = damping_time_s · k (SPEC §3.9).
  double crankshaft_stiffness_Nm_rad = 1.0e5;
  /// Input shaft 0.0018 (SPEC §3.9) + fixed and idler gears seen at the input (assumed 0.0004):
  /// with the disc, 0.0057 kg·m² to synchronize for 1->2 (SPEC §3.9).
  double input_shaft_inertia_kg_m2 = 0.0022;
  /// Output shaft with hubs, sleeves, final-drive pinion, plus differential and ring gear
  /// (0.02 kg·m² at the wheels) referred to the output shaft (assumed).
  double output_shaft_inertia_kg_m2 = 0.0068;
  double driven_wheel_inertia_kg_m2 = 1.0;       ///< 2 × 0.5 kg·m² (SPEC §3.9)
  double undriven_wheel_inertia_kg_m2 = 1.0;     ///< 2 × 0.5 kg·m², added to the vehicle as J/r²
  double main_shaft_stiffness_Nm_rad = 15000.0;  ///< SPEC §3.9 input-shaft stiffness
  /// Output shaft 30,000 N·m/rad (at the output shaft, = 333,000 at the wheels) in series with
  /// the half-shafts' 8,400 N·m/rad (SPEC §3.9), referred to the wheels.
  double secondary_stiffness_Nm_rad = 8193.0;
  double tyre_stiffness_Nm_rad = 22000.0;  ///< SPEC §3.9
  double damping_time_s = 0.003;           ///< d = 0.003 s · k for every shaft (SPEC §3.9)
  // Gearbox losses (thesis: lookup tables from bench data [97], not given): bearing and
  // churning drag T = (c0 + c1 |omega|) sgn(omega), assumed to give ≈0.5 N·m at 1700 1/min
  // on the input shaft (the drag that makes delta omega grow in stage 4).
  double input_drag_c0_Nm = 0.25;
  double input_drag_c1_Nm_s_rad = 1.5e-3;
  double output_drag_c0_Nm = 0.3;
  double output_drag_c1_Nm_s_rad = 2.0e-3;
  double drag_sign_speed_rad_s = 1.0;
  double brake_max_force_N = 10000.0;  ///< vehicle brake force at 100 % pedal (assumed ≈1 g)
  double brake_sign_speed_m_s = 0.05;
  /// false: no damping, drag, road load, engine drag or damper hysteresis (energy-conservation checks).
  bool losses_enabled = true;
};

// Open: the plate is lifted off (release travel beyond the kiss point), the capacity (eq. 2.13) is nil and the clutch
// transmits nothing whichever way the speeds differ, so no slip direction is tracked (engine and disc speeds may cross
// or run side by side at rounding distance without a mode change).
enum class ClutchMode : std::uint8_t { Slipping = 0, Stuck = 1, Open = 2 };

struct DrivelineModes {
  ClutchMode clutch = ClutchMode::Stuck;
  int slip_sign = 1;     ///< sign of omega_e − omega_cd while slipping (kept, unused, while open)
  int engaged_gear = 0;  ///< gear whose dog clutch carries torque (0: none)
  bool output_speed_held =
      false;  ///< bench "speed mode" load motor: wheels and vehicle held at constant speed (§6.2.1)
};

struct DrivelineState {
  double engine_speed_rad_s = 0.0;  ///< crank side (the engine map's speed, n_e)
  double crank_twist_rad = 0.0;     ///< crankshaft twist, crank minus flywheel
  double flywheel_speed_rad_s = 0.0;
  double disc_speed_rad_s = 0.0;
  double damper_twist_rad = 0.0;
  double input_speed_rad_s = 0.0;
  double main_twist_rad = 0.0;
  double output_speed_rad_s = 0.0;
  double secondary_twist_rad = 0.0;
  double wheel_speed_rad_s = 0.0;
  double tyre_twist_rad = 0.0;
  double vehicle_speed_m_s = 0.0;
};

struct DrivelineInputs {
  double engine_torque_Nm = 0.0;      ///< delivered engine torque (map or intervention)
  double clutch_capacity_Nm = 0.0;    ///< eq. 2.13 at the current release travel
  double sync_input_torque_Nm = 0.0;  ///< cone torque on the input shaft (the output shaft gets −i times it)
  /// Cone stuck (stage 2 after delta omega reached zero): the cone torque is whatever keeps
  /// delta omega at zero (sync_stick_torque_Nm) and sync_input_torque_Nm is ignored.
  bool sync_stuck = false;
  double sync_gear_ratio = 1.0;  ///< ratio of the gear whose synchronizer acts
  double engaged_ratio = 0.0;    ///< ratio of the engaged gear (0: none)
  double final_drive_ratio = 60.0 / 18.0;
  double brake_pedal_pct = 0.0;
  double road_grade_rad = 0.0;
};

/// Engine torque actually delivered: the accelerator map (with idle governor), limited by the
/// TCU's torque request when intervention is active (and kept within drag .. full load).
double delivered_engine_torque_Nm(const DrivelineParams& p, double accelerator_pct, bool intervention_active,
                                  double request_Nm, double engine_speed_rad_s);
/// Torque through the torsion damper (N·m, from disc to input shaft).
double damper_torque_Nm(const DrivelineParams& p, const DrivelineState& x);
/// Torque through the engaged gear's main-shaft spring-damper, at the input shaft (N·m).
double main_shaft_torque_Nm(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                            const DrivelineInputs& u);
/// Torque through the crankshaft spring-damper (N·m, from crank to flywheel).
double crankshaft_torque_Nm(const DrivelineParams& p, const DrivelineState& x);
/// Inertia on the clutch's engine side: the flywheel, or all of J_e without crank compliance.
double flywheel_inertia_kg_m2(const DrivelineParams& p);
/// Torque the clutch must carry to keep flywheel and disc stuck together (N·m).
double clutch_stick_torque_Nm(const DrivelineParams& p, const DrivelineState& x, const DrivelineInputs& u);
/// Torque the clutch transmits in the current mode.
double clutch_torque_Nm(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                        const DrivelineInputs& u);
/// Cone torque on the input shaft that keeps d(delta omega)/dt = 0 (i omega_2' = omega_1').
double sync_stick_torque_Nm(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                            const DrivelineInputs& u);
DrivelineState driveline_derivative(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x,
                                    const DrivelineInputs& u);
/// Kinetic energy of all inertias and the vehicle plus the energy in the shaft and tyre springs (J).
double driveline_energy_J(const DrivelineParams& p, const DrivelineModes& m, const DrivelineState& x);
/// Vehicle mass including the undriven wheels' inertia.
double vehicle_equivalent_mass_kg(const DrivelineParams& p);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_DRIVELINE_HPP
