// Two-stage torsion damper of the clutch disc (thesis §2.1.2/§2.2.2, Fig. 2.29): stage 1 (k1, idle
// springs) up to ±Δθ1, stage 2 (k2, driving springs) up to +Δθ2 (drive) / −Δθ2' (coast), then a stiff
// stop; friction hysteresis as a smooth term in the twist rate so it stays an ODE right-hand side.
// Values from SPEC §3.9 (the thesis identifies them on the bench but does not list them).
#ifndef AMTCAL_PLANT_TORSION_DAMPER_HPP
#define AMTCAL_PLANT_TORSION_DAMPER_HPP

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {

struct TorsionDamperParams {
  double stage1_stiffness_Nm_rad = 0.2 / kRadPerDeg;   ///< k1: 0.2 N·m/°, SPEC §3.9
  double stage2_stiffness_Nm_rad = 18.0 / kRadPerDeg;  ///< k2: 18 N·m/°, SPEC §3.9
  double stage1_limit_rad = 2.5 * kRadPerDeg;          ///< Δθ1 = ±2.5°, SPEC §3.9
  double drive_stop_rad = 10.0 * kRadPerDeg;           ///< Δθ2 on the drive side, +10°, SPEC §3.9
  double coast_stop_rad = 7.0 * kRadPerDeg;            ///< Δθ2 on the coast side, −7° (magnitude), SPEC §3.9
  /// Stop contact stiffness (assumed: ≈100·k2, stiff against the driveline, still integrable).
  double stop_stiffness_Nm_rad = 1.0e5;
  /// Friction (hysteresis) torque magnitude in stage 1 and stage 2: SPEC §3.9 "0.3 / 7 N·m"; read as
  /// the friction torque, so the loop is twice as wide (loading minus unloading curve = 2·T_h).
  double stage1_hysteresis_Nm = 0.3;
  double stage2_hysteresis_Nm = 7.0;
  /// Width over which the friction changes from stage 1 to stage 2 around Δθ1 (assumed, smooth C¹).
  double hysteresis_transition_rad = 0.25 * kRadPerDeg;
  /// Twist rate at which the friction reaches tanh(1) = 76 % of its value (assumed regularization).
  double hysteresis_rate_scale_rad_s = 0.1;
};

/// Spring part only (N·m): piecewise linear, continuous, odd except for the asymmetric stops.
double torsion_damper_spring_torque_Nm(const TorsionDamperParams& p, double twist_rad);

/// Potential energy stored in the springs (J): ∫₀^θ spring torque dθ (for energy balances).
double torsion_damper_spring_energy_J(const TorsionDamperParams& p, double twist_rad);

/// Friction torque magnitude at a twist (N·m): stage 1 value inside ±Δθ1, stage 2 beyond, C¹ blend.
double torsion_damper_hysteresis_Nm(const TorsionDamperParams& p, double twist_rad);

/// Transmitted torque (N·m): spring(θ) + T_h(θ)·tanh(θ̇/ω_s). Positive twist = engine side ahead.
double torsion_damper_torque_Nm(const TorsionDamperParams& p, double twist_rad, double twist_rate_rad_s);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_TORSION_DAMPER_HPP
