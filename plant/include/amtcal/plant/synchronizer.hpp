// Synchronizer torques and speed difference (thesis §2.1.2, eq. 2.8-2.9, Table 2.2, eq. 3.4).
// T_R = z_s F_S (d_e/2) mu_R / sin(alpha)                                   (eq. 2.8)
// T_Z = F_S (d_cd/2) (cos(beta/2) − mu_Z sin(beta/2)) / (sin(beta/2) + mu_Z cos(beta/2)) (eq. 2.9)
// The ring blocks the sleeve while T_R > T_Z (true for every synchronizer here, checked in the
// tests). Geometry is not in the thesis: SPEC §3.9 values.
#ifndef AMTCAL_PLANT_SYNCHRONIZER_HPP
#define AMTCAL_PLANT_SYNCHRONIZER_HPP

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {

struct SynchronizerParams {
  int friction_surfaces = 3;  ///< z_s, Table 2.2 (3 for 1st/2nd, 1 for 3rd/4th and 5th)
  double effective_diameter_m =
      0.060;  ///< d_e: for the triple cone z_s d_e/2 = 0.090 m (SPEC §3.9 sum of mean cone radii)
  double cone_half_angle_rad = 6.5 * kRadPerDeg;  ///< alpha = 6.5 deg (SPEC §3.9)
  double cone_friction = 0.10;                    ///< mu_R brass/Mo (SPEC §3.9)
  double chamfer_angle_rad =
      110.0 * kRadPerDeg;             ///< beta = 110 deg opening angle, i.e. beta/2 = 55 deg half-angle (SPEC §3.9)
  double chamfer_friction = 0.08;     ///< mu_Z (SPEC §3.9)
  double blocker_diameter_m = 0.076;  ///< d_cd: 76 mm for 1/2, 66 mm for 3-5 (SPEC §3.9)
  /// true: hub on the output shaft, idler gears driven by the input shaft (1/2, 5, R);
  /// false: hub on the input shaft, idler gears on the output shaft (3/4, "swapped" in eq. 3.4).
  bool hub_on_output_shaft = true;
};

/// eq. 2.8 (N·m), zero for a non-positive sleeve force.
double sync_friction_torque_Nm(const SynchronizerParams& p, double shift_force_N);
/// eq. 2.9 (N·m), zero for a non-positive sleeve force.
double sync_indexing_torque_Nm(const SynchronizerParams& p, double shift_force_N);

/// Slip of the synchronizer of a gear with ratio i referred to the input shaft, the quantity the
/// plant's sleeve stages integrate and compare: omega_2 i − omega_1 (the output-shaft speed seen
/// at the input through the gear to be engaged, minus the input-shaft speed). Negative for an
/// upshift (the input shaft must slow down), positive for a downshift.
double sync_slip_at_input_rad_s(double gear_ratio, double input_speed_rad_s, double output_speed_rad_s);

/// Speed difference of eq. 3.4 (hub minus idler gear, the thesis's delta omega): the slip at the
/// input shaft times sync_torque_to_input_factor, i.e. divided by i for an output-shaft hub.
/// Equivalent to tcu::sync_speed_difference_rad_s (tested against it in tests/calib).
double sync_speed_difference_rad_s(const SynchronizerParams& p, double gear_ratio, double input_speed_rad_s,
                                   double output_speed_rad_s);

/// Factor that turns the cone friction torque into the torque on the input shaft: the cone acts
/// on the idler gear (output-shaft hub, seen at the input through 1/i) or directly on the input
/// shaft (input-shaft hub). The output shaft receives −i times the input-shaft torque.
double sync_torque_to_input_factor(const SynchronizerParams& p, double gear_ratio);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SYNCHRONIZER_HPP
