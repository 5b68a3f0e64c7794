#include "amtcal/plant/shift_actuator.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {

namespace {

// Slope of the falling flank into the gear notch, chosen so that the pin is back at its neutral
// height at the notch bottom (the ramp integrates to zero).
double falling_slope(const DetentParams& p) {
  return p.max_ramp_slope * p.crest_travel_m / (p.notch_travel_m - p.crest_travel_m);
}
}  // namespace

double cylinder_force_N(const ShiftActuatorParams& p, double pcv1_pressure_Pa, double pcv2_pressure_Pa) {
  return (pcv1_pressure_Pa - pcv2_pressure_Pa) * p.piston_area_m2;
}

// Never below the dead volume: the sleeve's end stops lie inside the cylinder stroke.
double pcv1_chamber_volume_m3(const ShiftActuatorParams& p, double travel_m) {
  return p.chamber_dead_volume_m3 + p.piston_area_m2 * std::max(0.0, p.half_stroke_m + travel_m);
}

double pcv2_chamber_volume_m3(const ShiftActuatorParams& p, double travel_m) {
  return p.chamber_dead_volume_m3 + p.piston_area_m2 * std::max(0.0, p.half_stroke_m - travel_m);
}

double detent_ramp_slope(const DetentParams& p, double d) {
  if (d <= 0.0) return 0.0;
  if (d <= p.crest_travel_m) return p.max_ramp_slope * std::sin(kPi * d / p.crest_travel_m);
  if (d <= p.notch_travel_m) {
    return -falling_slope(p) * std::sin(kPi * (d - p.crest_travel_m) / (p.notch_travel_m - p.crest_travel_m));
  }
  return 0.0;
}

double detent_spring_force_N(const DetentParams& p, double d) {
  // Pin lift = integral of the ramp slope.
  double lift = 0.0;
  const double top = p.max_ramp_slope * p.crest_travel_m * 2.0 / kPi;  // lift at the crest
  if (d <= 0.0) {
    lift = 0.0;
  } else if (d <= p.crest_travel_m) {
    lift = top * 0.5 * (1.0 - std::cos(kPi * d / p.crest_travel_m));
  } else if (d <= p.notch_travel_m) {
    lift = top * 0.5 * (1.0 + std::cos(kPi * (d - p.crest_travel_m) / (p.notch_travel_m - p.crest_travel_m)));
  }
  return p.pin_preload_N + p.pin_stiffness_N_m * lift;
}

double detent_locking_force_N(const DetentParams& p, double travel_m, double velocity_m_s) {
  // eq. 2.7 in the frame "away from neutral": F = F_spring tan(gamma + delta s), s = +1 moving
  // outward, −1 inward (smoothed). Mapped back to sleeve coordinates with the side's sign; the
  // friction term stays an odd, continuous function of v through neutral.
  const double side = travel_m >= 0.0 ? 1.0 : -1.0;
  const double d = std::abs(travel_m);
  const double gamma = std::atan(detent_ramp_slope(p, d));
  const double outward = std::tanh(side * velocity_m_s / p.friction_sign_speed_m_s);
  return side * detent_spring_force_N(p, d) * std::tan(gamma + p.friction_angle_rad * outward);
}

double bearing_friction_N(const ShiftActuatorParams& p, double velocity_m_s) {
  return p.bearing_coulomb_N * std::tanh(velocity_m_s / p.bearing_sign_speed_m_s) +
         p.bearing_viscous_N_s_m * velocity_m_s;
}

double sleeve_applied_force_N(const ShiftActuatorParams& p, double pcv1_pressure_Pa, double pcv2_pressure_Pa,
                              double travel_m, double velocity_m_s) {
  return cylinder_force_N(p, pcv1_pressure_Pa, pcv2_pressure_Pa) -
         detent_locking_force_N(p.detent, travel_m, velocity_m_s) - bearing_friction_N(p, velocity_m_s);
}

}  // namespace amtcal::plant
