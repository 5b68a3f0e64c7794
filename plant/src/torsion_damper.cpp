// Two-stage torsion damper, Fig. 2.29 with SPEC §3.9 values. See torsion_damper.hpp.
#include "amtcal/plant/torsion_damper.hpp"

#include <algorithm>
#include <cmath>

namespace amtcal::plant {
namespace {

/// Spring torque and energy for a positive twist magnitude with stop angle `stop_rad`.
struct SpringSide {
  double torque_Nm;
  double energy_J;
};

SpringSide spring_side(const TorsionDamperParams& p, double magnitude_rad, double stop_rad) {
  const double k1 = p.stage1_stiffness_Nm_rad, k2 = p.stage2_stiffness_Nm_rad, ks = p.stop_stiffness_Nm_rad;
  const double a1 = p.stage1_limit_rad;
  if (magnitude_rad <= a1) {
    return {k1 * magnitude_rad, 0.5 * k1 * magnitude_rad * magnitude_rad};
  }
  const double t1 = k1 * a1, e1 = 0.5 * k1 * a1 * a1;
  if (magnitude_rad <= stop_rad) {
    const double d = magnitude_rad - a1;
    return {t1 + k2 * d, e1 + t1 * d + 0.5 * k2 * d * d};
  }
  const double d2 = stop_rad - a1;
  const double t2 = t1 + k2 * d2, e2 = e1 + t1 * d2 + 0.5 * k2 * d2 * d2;
  const double d = magnitude_rad - stop_rad;
  return {t2 + ks * d, e2 + t2 * d + 0.5 * ks * d * d};
}

SpringSide spring(const TorsionDamperParams& p, double twist_rad) {
  if (twist_rad >= 0.0) {
    return spring_side(p, twist_rad, p.drive_stop_rad);
  }
  const SpringSide s = spring_side(p, -twist_rad, p.coast_stop_rad);
  return {-s.torque_Nm, s.energy_J};
}

}  // namespace

double torsion_damper_spring_torque_Nm(const TorsionDamperParams& p, double twist_rad) {
  return spring(p, twist_rad).torque_Nm;
}

double torsion_damper_spring_energy_J(const TorsionDamperParams& p, double twist_rad) {
  return spring(p, twist_rad).energy_J;
}

double torsion_damper_hysteresis_Nm(const TorsionDamperParams& p, double twist_rad) {
  // Smoothstep 3u² − 2u³ across [Δθ1 − w/2, Δθ1 + w/2]: the stage 2 friction device engages with
  // the stage 2 springs, without a jump in the right-hand side.
  const double u = std::clamp((std::abs(twist_rad) - p.stage1_limit_rad) / p.hysteresis_transition_rad + 0.5, 0.0, 1.0);
  const double w = u * u * (3.0 - 2.0 * u);
  return p.stage1_hysteresis_Nm + (p.stage2_hysteresis_Nm - p.stage1_hysteresis_Nm) * w;
}

double torsion_damper_torque_Nm(const TorsionDamperParams& p, double twist_rad, double twist_rate_rad_s) {
  return torsion_damper_spring_torque_Nm(p, twist_rad) +
         torsion_damper_hysteresis_Nm(p, twist_rad) * std::tanh(twist_rate_rad_s / p.hysteresis_rate_scale_rad_s);
}

}  // namespace amtcal::plant
