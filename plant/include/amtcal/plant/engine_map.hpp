// Engine torque characteristics of the 1.4 l 77 kW petrol engine (thesis §6.2.2, Table A.5):
// full-load curve, fuel-cut drag, part load by the accelerator pedal, an idle-speed governor and
// the maximum-speed fuel cut. Pure functions; speeds in rad/s, torques in N·m (positive = driving).
// The thesis gives no map: the values are SPEC §3.9's; see docs/model/characteristics.md.
#ifndef AMTCAL_PLANT_ENGINE_MAP_HPP
#define AMTCAL_PLANT_ENGINE_MAP_HPP

#include <array>

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {

struct EngineParams {
  static constexpr int kFullLoadPoints = 7;
  /// Full-load curve, SPEC §3.9 (1/min : N·m); 118.6 N·m at 6200 1/min is the rated 77 kW.
  std::array<double, kFullLoadPoints> full_load_speed_rpm = {800.0, 1500.0, 2500.0, 3500.0, 4250.0, 5000.0, 6200.0};
  std::array<double, kFullLoadPoints> full_load_torque_Nm = {90.0, 108.0, 118.0, 124.0, 130.0, 127.0, 118.6};
  /// Fuel-cut drag T = −(c0 + c1 n + c2 n²), n in 1000/min, SPEC §3.9.
  double drag_c0_Nm = 9.0;
  double drag_c1_Nm = 3.0;
  double drag_c2_Nm = 0.25;
  /// Speed scale of the smooth sign that turns drag against the motion near standstill (assumed).
  double drag_sign_speed_rad_s = 1.0;
  /// Idle speed, thesis §6.2.2 (about 600 1/min).
  double idle_speed_rpm = 600.0;
  /// Proportional idle governor gain (assumed: 2 N·m per rad/s, i.e. ≈21 N·m per 100 1/min droop).
  double idle_governor_gain_Nm_s_rad = 2.0;
  /// Maximum-speed fuel cut: full fuel up to cutoff_start, none from cutoff_end (assumed limiter).
  double cutoff_start_rpm = 6300.0;
  double cutoff_end_rpm = 6500.0;
  /// Engine + flywheel inertia, SPEC §3.9 (for the dynamics; not used by the map itself).
  double inertia_kg_m2 = 0.11;
};

/// Full-load torque (N·m) at a speed: linear between the SPEC points (exact at them), constant
/// below the first and above the last point. Not reduced by the speed cut-off.
double engine_full_load_torque_Nm(const EngineParams& p, double speed_rad_s);

/// Fuel-cut drag torque (N·m, negative for positive speed): −(c0 + c1 n + c2 n²)·tanh(ω/ω_s).
double engine_drag_torque_Nm(const EngineParams& p, double speed_rad_s);

/// Fuel fraction in [0, 1] the idle governor requests: enough to cancel the drag at idle speed
/// plus gain·(ω_idle − ω), as a share of the full-load−drag span; 0 well above idle.
double idle_governor_fraction(const EngineParams& p, double speed_rad_s);

/// Torque (N·m) the idle governor adds above the drag torque at this speed (>= 0).
double idle_governor_torque_Nm(const EngineParams& p, double speed_rad_s);

/// Max-speed cut factor in [0, 1]: 1 below cutoff_start, 0 above cutoff_end, linear between.
double engine_speed_cutoff_factor(const EngineParams& p, double speed_rad_s);

/// Delivered engine torque (N·m) for an accelerator position (0..100 %, clamped) and speed:
/// T = T_drag + u·(T_full − T_drag), u = max(pedal/100, idle governor)·cut-off factor.
/// Monotone non-decreasing in the pedal; equals the drag at 0 % above the governor's range.
double engine_torque_Nm(const EngineParams& p, double accelerator_pct, double speed_rad_s);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_ENGINE_MAP_HPP
