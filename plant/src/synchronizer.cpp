#include "amtcal/plant/synchronizer.hpp"

#include <cmath>

namespace amtcal::plant {

double sync_friction_torque_Nm(const SynchronizerParams& p, double shift_force_N) {
  if (shift_force_N <= 0.0) return 0.0;
  return p.friction_surfaces * shift_force_N * 0.5 * p.effective_diameter_m * p.cone_friction /
         std::sin(p.cone_half_angle_rad);  // eq. 2.8
}

double sync_indexing_torque_Nm(const SynchronizerParams& p, double shift_force_N) {
  if (shift_force_N <= 0.0) return 0.0;
  const double half = 0.5 * p.chamfer_angle_rad;
  const double mu = p.chamfer_friction;
  return shift_force_N * 0.5 * p.blocker_diameter_m * (std::cos(half) - mu * std::sin(half)) /
         (std::sin(half) + mu * std::cos(half));  // eq. 2.9
}

double sync_slip_at_input_rad_s(double gear_ratio, double input_speed_rad_s, double output_speed_rad_s) {
  return output_speed_rad_s * gear_ratio - input_speed_rad_s;
}

double sync_torque_to_input_factor(const SynchronizerParams& p, double gear_ratio) {
  return p.hub_on_output_shaft ? 1.0 / gear_ratio : 1.0;
}

double sync_speed_difference_rad_s(const SynchronizerParams& p, double gear_ratio, double input_speed_rad_s,
                                   double output_speed_rad_s) {
  return sync_slip_at_input_rad_s(gear_ratio, input_speed_rad_s, output_speed_rad_s) *
         sync_torque_to_input_factor(p, gear_ratio);  // eq. 3.4
}

}  // namespace amtcal::plant
