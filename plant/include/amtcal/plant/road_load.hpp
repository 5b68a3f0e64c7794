// Driving resistance of the vehicle, thesis eq. 6.1 with Table A.9: rolling, aerodynamic and
// gradient resistance. Pure functions, SI units. (Eq. 6.1's factor ½ and r_v turn this force
// into the torque of one bench brake motor; the plant applies the whole force to the vehicle.)
#ifndef AMTCAL_PLANT_ROAD_LOAD_HPP
#define AMTCAL_PLANT_ROAD_LOAD_HPP

namespace amtcal::plant {

struct VehicleParams {
  double mass_kg = 1060.0;                   ///< m_v, Table A.9
  double rolling_resistance_factor = 0.023;  ///< f_R, Table A.9
  double air_density_kg_m3 = 1.2041;         ///< ρ_L, Table A.9 (N s²/m⁴)
  double drag_coefficient = 0.26;            ///< c_W, Table A.9
  double frontal_area_m2 = 2.31;             ///< A, Table A.9
  double gravity_m_s2 = 9.81;                ///< g
  double tyre_dynamic_radius_m = 0.271;      ///< r_v; SPEC §3.9 dynamic radius of the 155/65 R14 tyre
  /// Speed scale of the smooth sign of the rolling resistance (assumed: 0.01 m/s; the sign is
  /// exactly ±1 in double precision above ≈0.2 m/s).
  double rolling_sign_speed_m_s = 0.01;
};

/// Resistance force (N, positive = opposing forward motion) at a vehicle speed (m/s, negative in
/// reverse) and road grade angle (rad, positive uphill), eq. 6.1:
/// F = f_R m g cos α · sgn(v) + ½ ρ_L c_W A v|v| + m g sin α, sgn smoothed as tanh(v/v_s).
double road_load_N(const VehicleParams& p, double speed_m_s, double grade_rad);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_ROAD_LOAD_HPP
