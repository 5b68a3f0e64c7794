#include "amtcal/plant/clutch_actuator.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/plant/pressure_control_valve.hpp"

namespace amtcal::plant {

namespace {
double opening(const ClutchActuatorParams& p, double beyond_A) {
  return std::clamp((beyond_A - p.overlap_current_A) / p.full_open_current_span_A, 0.0, 1.0);
}
}  // namespace

double clutch_valve_supply_area_m2(const ClutchActuatorParams& p, double current_A) {
  return p.max_area_m2 * opening(p, current_A - p.null_current_A);
}

double clutch_valve_release_area_m2(const ClutchActuatorParams& p, double current_A) {
  return p.max_area_m2 * opening(p, p.null_current_A - current_A);
}

double clutch_valve_supply_draw_m3_s(const ClutchActuatorParams& p, const ClutchActuatorState& x,
                                     const ClutchActuatorInputs& u) {
  return orifice_flow_m3_s(p.discharge_coefficient, clutch_valve_supply_area_m2(p, x.current_A),
                           u.supply_pressure_Pa - x.pressure_Pa, p.fluid_density_kg_m3, p.flow_regularization_Pa);
}

double clutch_valve_flow_m3_s(const ClutchActuatorParams& p, const ClutchActuatorState& x,
                              const ClutchActuatorInputs& u) {
  const double release =
      orifice_flow_m3_s(p.discharge_coefficient, clutch_valve_release_area_m2(p, x.current_A),
                        x.pressure_Pa - u.tank_pressure_Pa, p.fluid_density_kg_m3, p.flow_regularization_Pa);
  return clutch_valve_supply_draw_m3_s(p, x, u) - release;  // eq. 2.10
}

double clutch_release_travel_m(const ClutchActuatorParams& p, double piston_position_m) {
  return p.fork_ratio * piston_position_m;
}

double clutch_contact_travel_m(const ClutchActuatorParams& p, double piston_position_m) {
  constexpr double kContactTravel_m = 1.0e-7;
  return std::max(clutch_release_travel_m(p, piston_position_m), kContactTravel_m);
}

double clutch_piston_net_force_N(const ClutchActuatorParams& p, const ClutchActuatorState& x,
                                 const ClutchActuatorInputs& u) {
  const double f_counter = u.counter_force_N;
  const double f_friction = p.coulomb_friction_N * std::tanh(x.piston_velocity_m_s / p.friction_sign_speed_m_s) +
                            p.viscous_friction_N_s_m * x.piston_velocity_m_s;
  return x.pressure_Pa * p.piston_area_m2 - f_friction - p.fork_ratio * f_counter;  // eq. 2.11
}

ClutchActuatorState clutch_actuator_derivative(const ClutchActuatorParams& p, StopMode stop,
                                               const ClutchActuatorState& x, const ClutchActuatorInputs& u) {
  ClutchActuatorState d;
  d.current_A = (u.coil_voltage_V - p.coil_resistance_Ohm * x.current_A) / p.coil_inductance_H;
  d.piston_position_m = stop == StopMode::Free ? x.piston_velocity_m_s : 0.0;
  d.piston_velocity_m_s = end_stop_acceleration(stop, clutch_piston_net_force_N(p, x, u) / p.piston_mass_kg);
  const double volume = p.dead_volume_m3 + p.piston_area_m2 * x.piston_position_m;
  const double k = effective_bulk_modulus_Pa(p.bulk_modulus_Pa, x.pressure_Pa);
  d.pressure_Pa = k / volume * (clutch_valve_flow_m3_s(p, x, u) - p.piston_area_m2 * d.piston_position_m);  // eq. 2.12
  return d;
}

}  // namespace amtcal::plant
