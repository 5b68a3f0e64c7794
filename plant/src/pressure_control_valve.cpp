#include "amtcal/plant/pressure_control_valve.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {

namespace {

// Notch first, then the full circumference.
double metering_area_m2(const PcvParams& p, double opening_m) {
  if (opening_m <= 0.0) return 0.0;
  if (opening_m <= p.notch_depth_m) return p.notch_width_m * opening_m;
  return p.notch_width_m * p.notch_depth_m + kPi * p.metering_diameter_m * (opening_m - p.notch_depth_m);
}
}  // namespace

double pcv_supply_area_m2(const PcvParams& p, double position_m) { return metering_area_m2(p, position_m); }

double pcv_release_area_m2(const PcvParams& p, double position_m) {
  return metering_area_m2(p, -position_m - p.release_overlap_m);
}

double orifice_flow_m3_s(double discharge_coefficient, double area_m2, double dp_Pa, double density_kg_m3,
                         double regularization_Pa) {
  // sign(dp) sqrt(|dp|) = dp / sqrt(|dp|), smoothed: dp / (dp^2 + r^2)^(1/4).
  const double root = dp_Pa / std::sqrt(std::sqrt(dp_Pa * dp_Pa + regularization_Pa * regularization_Pa));
  return discharge_coefficient * area_m2 * std::sqrt(2.0 / density_kg_m3) * root;
}

PcvFlows pcv_flows(const PcvParams& p, const PcvState& x, const PcvInputs& u) {
  PcvFlows f;
  const double a_f = pcv_supply_area_m2(p, x.position_m);
  const double a_d = pcv_release_area_m2(p, x.position_m);
  // eq. 2.5: supply branch when the plunger is left, release branch when it is right.
  f.from_supply_m3_s = orifice_flow_m3_s(p.discharge_coefficient, a_f, u.supply_pressure_Pa - x.output_pressure_Pa,
                                         p.fluid_density_kg_m3, p.flow_regularization_Pa);
  f.to_release_m3_s = orifice_flow_m3_s(p.discharge_coefficient, a_d, x.output_pressure_Pa - u.tank_pressure_Pa,
                                        p.fluid_density_kg_m3, p.flow_regularization_Pa);
  f.chamber_leakage_m3_s = p.chamber_leakage_m3_s_Pa * (x.output_pressure_Pa - u.tank_pressure_Pa);
  return f;
}

double pcv_bernoulli_force_N(const PcvParams& p, const PcvState& x, const PcvInputs& u) {
  // eq. 2.2: F_B = 2 Cd Cv [A_d (Po − Pr) cos(theta_d) − A_f (Ps − Po) cos(theta_f)].
  const double a_f = pcv_supply_area_m2(p, x.position_m);
  const double a_d = pcv_release_area_m2(p, x.position_m);
  const double c = std::cos(p.jet_angle_rad);
  return 2.0 * p.discharge_coefficient * p.velocity_coefficient *
         (a_d * (x.output_pressure_Pa - u.tank_pressure_Pa) * c -
          a_f * (u.supply_pressure_Pa - x.output_pressure_Pa) * c);
}

double pcv_net_force_N(const PcvParams& p, const PcvState& x, const PcvInputs& u) {
  const double f_magnetic = p.converter_constant_N_A * x.current_A;                          // eq. 2.2, dL/dx = 0
  const double f_spring0 = p.converter_constant_N_A * p.null_current_A + p.preload_force_N;  // eq. 2.1
  const double f_spring = p.spring_stiffness_N_m * x.position_m;
  const double f_pressure = x.output_pressure_Pa * p.slider_area_m2;
  const double f_friction = p.coulomb_friction_N * std::tanh(x.velocity_m_s / p.friction_sign_speed_m_s) +
                            p.viscous_friction_N_s_m * x.velocity_m_s;
  return f_magnetic + p.preload_force_N - f_pressure + pcv_bernoulli_force_N(p, x, u) - f_spring - f_spring0 -
         f_friction;
}

double pcv_steady_pressure_Pa(const PcvParams& p, double current_A) {
  return std::max(0.0, p.converter_constant_N_A * (current_A - p.null_current_A) / p.slider_area_m2);
}

double effective_bulk_modulus_Pa(double bulk_modulus_Pa, double pressure_Pa) {
  constexpr double kKnee_Pa = -0.7e5;
  constexpr double kWidth_Pa = 0.02e5;
  // Below the knee the pressure state stands for the void (released air and vapour) in the
  // chamber: void = V * integral dp / K. Without a floor K falls like exp(-depth / width), so
  // 0.3 bar below the knee one pascal would stand for V * 3e-3 of void and an error of the
  // solver's absolute tolerance (50 Pa) for a void of several chamber volumes that no inflow
  // refills: the chamber stayed dead after a rounding-level overshoot (docs/MODEL.md §2.2).
  // The floor is the stiffness of oil with about 1 % undissolved air at atmospheric pressure
  // (K ~ p_abs / air fraction ~ 10 MPa): the void stays what the flows made it.
  constexpr double kFloor = 1e-2;
  return bulk_modulus_Pa * (kFloor + (1.0 - kFloor) / (1.0 + std::exp(-(pressure_Pa - kKnee_Pa) / kWidth_Pa)));
}

PcvState pcv_derivative(const PcvParams& p, StopMode stop, const PcvState& x, const PcvInputs& u) {
  return pcv_derivative(p, stop, x, u, pcv_net_force_N(p, x, u), pcv_flows(p, x, u));
}

PcvState pcv_derivative(const PcvParams& p, StopMode stop, const PcvState& x, const PcvInputs& u, double net_force_N,
                        const PcvFlows& f) {
  PcvState d;
  d.current_A = (u.coil_voltage_V - p.coil_resistance_Ohm * x.current_A) / p.coil_inductance_H;
  d.position_m = stop == StopMode::Free ? x.velocity_m_s : 0.0;
  d.velocity_m_s = end_stop_acceleration(stop, net_force_N / p.plunger_mass_kg);
  const double k = effective_bulk_modulus_Pa(p.bulk_modulus_Pa, x.output_pressure_Pa);
  d.output_pressure_Pa = k / u.chamber_volume_m3 *
                         (f.from_supply_m3_s - f.to_release_m3_s - f.chamber_leakage_m3_s - u.chamber_volume_rate_m3_s);
  return d;
}

}  // namespace amtcal::plant
