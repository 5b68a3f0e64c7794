// Road load, thesis eq. 6.1, Table A.9.
#include "amtcal/plant/road_load.hpp"

#include <cmath>

namespace amtcal::plant {

double road_load_N(const VehicleParams& p, double speed_m_s, double grade_rad) {
  const double weight_N = p.mass_kg * p.gravity_m_s2;
  // Rolling resistance opposes the motion; tanh keeps the right-hand side smooth through v = 0.
  const double rolling_N =
      p.rolling_resistance_factor * weight_N * std::cos(grade_rad) * std::tanh(speed_m_s / p.rolling_sign_speed_m_s);
  const double aero_N =
      0.5 * p.air_density_kg_m3 * p.drag_coefficient * p.frontal_area_m2 * speed_m_s * std::abs(speed_m_s);
  const double grade_N = weight_N * std::sin(grade_rad);
  return rolling_N + aero_N + grade_N;
}

}  // namespace amtcal::plant
