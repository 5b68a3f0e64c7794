// Shift actuator (thesis §2.1.2, eq. 2.6-2.7, Fig. 2.8-2.12): the two PCV output chambers act on
// the piston rocker (PCV1 pushes towards 2nd/4th = positive travel, PCV2 towards 1st/3rd/5th/R =
// negative travel); the rocker turns the selector shaft, the fork moves the gearshift sleeve.
// Rocker, shaft, fork and sleeve are one translating mass along the sleeve travel x
// (x = 0 neutral). Forces (eq. 2.6): F_S = F_cylinder − F_locking − F_bf − F_a, with the detent
// locking force of eq. 2.7, F_locking = F_spring tan(gamma + delta), over a ramp profile of the
// shape of Fig. 2.12 (resisting out of neutral, assisting into the gear notch; forward and
// backward differ by the friction angle delta).
#ifndef AMTCAL_PLANT_SHIFT_ACTUATOR_HPP
#define AMTCAL_PLANT_SHIFT_ACTUATOR_HPP

namespace amtcal::plant {

struct DetentParams {
  double pin_preload_N = 88.0;       ///< assumed: gives the 66 N peak of SPEC §3.9 at 2 mm (forward)
  double pin_stiffness_N_m = 2.0e4;  ///< assumed detent spring rate (20 N/mm)
  double crest_travel_m =
      4.0e-3;  ///< assumed: ramp crest between neutral and gear notch; peak slope at 2 mm (SPEC §3.9)
  double notch_travel_m = 9.5e-3;           ///< assumed: gear notch bottom just before the 10 mm end stop
  double max_ramp_slope = 0.525;            ///< tan(gamma) at the steepest point of the neutral ramp (27.7 deg)
  double friction_angle_rad = 0.0997;       ///< delta = atan(0.1), pin/ramp friction coefficient 0.1 (assumed)
  double friction_sign_speed_m_s = 2.0e-3;  ///< smooth sign of the direction of motion
};

struct ShiftActuatorParams {
  double piston_area_m2 = 3.1e-4;          ///< SPEC §3.9: 3.1 cm² (850 N at 27 bar)
  double chamber_dead_volume_m3 = 8.0e-6;  ///< assumed: PCV line/hose plus chamber end clearance (8 cm³)
  double half_stroke_m = 10.5e-3;          ///< each chamber's piston travel from neutral to its bottom (assumed)
  double moving_mass_kg = 0.9;             ///< SPEC §3.9: sleeve + fork + rod + piston
  double bearing_coulomb_N = 5.0;          ///< F_bf Coulomb part (assumed)
  double bearing_viscous_N_s_m = 20.0;     ///< F_bf viscous part (assumed)
  double bearing_sign_speed_m_s = 2.0e-3;
  DetentParams detent;
  double sensor_neutral_mm = 20.0;  ///< gear position sensor reads 20 mm in neutral (thesis trajectories run 10-30 mm)
};

/// Cylinder force on the sleeve (N, positive towards 2nd/4th) from the two chamber pressures.
double cylinder_force_N(const ShiftActuatorParams& p, double pcv1_pressure_Pa, double pcv2_pressure_Pa);
/// Volumes (m³) and volume rates of the PCV1 and PCV2 chambers at sleeve travel x and speed v.
double pcv1_chamber_volume_m3(const ShiftActuatorParams& p, double travel_m);
double pcv2_chamber_volume_m3(const ShiftActuatorParams& p, double travel_m);
/// Detent ramp slope tan(gamma) at a distance from neutral (Fig. 2.12 ramp profile).
double detent_ramp_slope(const DetentParams& p, double distance_from_neutral_m);
/// Detent pin spring force at a distance from neutral (pin lifted by the ramp height).
double detent_spring_force_N(const DetentParams& p, double distance_from_neutral_m);
/// Locking force of eq. 2.7 in sleeve coordinates (N, positive = pushing towards negative x,
/// i.e. it is subtracted from the cylinder force like in eq. 2.6).
double detent_locking_force_N(const DetentParams& p, double travel_m, double velocity_m_s);
/// Bearing friction F_bf (N, same sign convention as the locking force).
double bearing_friction_N(const ShiftActuatorParams& p, double velocity_m_s);
/// F_cylinder − F_locking − F_bf: the force that accelerates the sleeve or presses it on a ring.
double sleeve_applied_force_N(const ShiftActuatorParams& p, double pcv1_pressure_Pa, double pcv2_pressure_Pa,
                              double travel_m, double velocity_m_s);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SHIFT_ACTUATOR_HPP
