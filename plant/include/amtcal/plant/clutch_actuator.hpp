// Clutch actuator (thesis §2.2.1, eq. 2.10-2.12, Fig. 2.20-2.21): proportional valve with coil
// dynamics, clutch cylinder piston, release fork. The counter force comes from the clutch
// characteristics (release_force_N: disk spring, plate, fingers, mechanical stop).
//   coil:     L di/dt = u − R i
//   valve:    q_PV = Cd A_f(i) sqrt(2 (Ps − Pc)/rho)  or  −Cd A_d(i) sqrt(2 (Pc − Pr)/rho)   (eq. 2.10)
//   piston:   m a = Pc A − F_friction − k_fork F_counter                                     (eq. 2.11)
//   pressure: Pc' = K_c / (V0 + A x) (q_PV − A v)                                            (eq. 2.12)
// Release-bearing travel = k_fork · piston travel (virtual work of the fork lever).
#ifndef AMTCAL_PLANT_CLUTCH_ACTUATOR_HPP
#define AMTCAL_PLANT_CLUTCH_ACTUATOR_HPP

#include "amtcal/plant/end_stop.hpp"

namespace amtcal::plant {

struct ClutchActuatorParams {
  double coil_inductance_H = 0.01;   ///< assumed equal to the PCV coil (Table A.2)
  double coil_resistance_Ohm = 5.0;  ///< assumed equal to the PCV coil (SPEC §3.9)
  /// Spring-centred proportional valve (assumed): release port open at zero current (clutch
  /// closes when de-energized), middle (hold) at null_current, supply open above.
  double null_current_A = 1.0;
  double overlap_current_A = 0.05;        ///< dead band each side of the null current
  double full_open_current_span_A = 0.6;  ///< current beyond the dead band for full opening
  double max_area_m2 = 4.7e-6;            ///< pi·5 mm·0.3 mm (assumed, like the PCV metering edge)
  double discharge_coefficient = 0.61;    ///< Table A.2 value reused
  double fluid_density_kg_m3 = 830.0;     ///< Table A.2
  double bulk_modulus_Pa = 1200.0e6;      ///< K_c, Table A.2
  double piston_area_m2 = 2.545e-4;       ///< SPEC §3.9: clutch piston Ø18 mm
  double dead_volume_m3 = 5.0e-6;         ///< V0 of eq. 2.12, feed line (assumed 5 cm³)
  double piston_mass_kg = 0.3;            ///< piston + rod + fork reflected (assumed)
  double coulomb_friction_N = 10.0;       ///< seal friction (assumed)
  double viscous_friction_N_s_m = 200.0;  ///< seal + release-bearing damping (assumed)
  double friction_sign_speed_m_s = 2.0e-3;
  /// eq. 2.11's lever ratio: piston force = k_fork · bearing force. SPEC §3.9 gives the fork
  /// ratio 2.0, read as a force-multiplying lever (bearing force = 2 × piston force), so k_fork = 0.5.
  double fork_ratio = 0.5;
  EndStops stops{0.0, 0.020};  ///< piston rest (clutch closed) and cylinder bottom (assumed 20 mm)
  double flow_regularization_Pa = 2.0e3;
};

struct ClutchActuatorState {
  double current_A = 0.0;
  double piston_position_m = 0.0;
  double piston_velocity_m_s = 0.0;
  double pressure_Pa = 0.0;
};

struct ClutchActuatorInputs {
  double coil_voltage_V = 0.0;
  double supply_pressure_Pa = 0.0;
  double tank_pressure_Pa = 0.0;
  /// F_counter of eq. 2.11: the release-bearing force of the clutch characteristics at the
  /// current travel (ClutchCharacteristic::forces, evaluated at the contact-side limit at rest).
  double counter_force_N = 0.0;
};

double clutch_valve_supply_area_m2(const ClutchActuatorParams& p, double current_A);
double clutch_valve_release_area_m2(const ClutchActuatorParams& p, double current_A);
/// Signed valve flow into the cylinder (eq. 2.10) and the part drawn from the supply (>= 0).
double clutch_valve_flow_m3_s(const ClutchActuatorParams& p, const ClutchActuatorState& x,
                              const ClutchActuatorInputs& u);
double clutch_valve_supply_draw_m3_s(const ClutchActuatorParams& p, const ClutchActuatorState& x,
                                     const ClutchActuatorInputs& u);
/// Release-bearing travel for the piston position.
double clutch_release_travel_m(const ClutchActuatorParams& p, double piston_position_m);
/// Travel at which the counter force is evaluated: the bearing rests on the fingers at zero
/// travel, so the contact-side limit keeps the force continuous at the rest stop.
double clutch_contact_travel_m(const ClutchActuatorParams& p, double piston_position_m);
/// Net piston force of eq. 2.11 (everything except the stops).
double clutch_piston_net_force_N(const ClutchActuatorParams& p, const ClutchActuatorState& x,
                                 const ClutchActuatorInputs& u);
ClutchActuatorState clutch_actuator_derivative(const ClutchActuatorParams& p, StopMode stop,
                                               const ClutchActuatorState& x, const ClutchActuatorInputs& u);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_CLUTCH_ACTUATOR_HPP
