// Pressure control valve PCV1/PCV2 (thesis §2.1.1, eq. 2.1-2.5, Fig. 2.5-2.7, Table A.2):
// coil electrical dynamics, plunger with magnetic, pressure, Bernoulli, spring and friction
// forces between two end stops, orifice flows of the three-way metering edges and the
// pressure of the output chamber (which is the shift-cylinder chamber it feeds, eq. 2.12).
//
// Coordinate: x = plunger travel towards the supply side ("left" in Fig. 2.5), x = 0 at the
// supply metering edge. 0 < x opens supply -> output; x < −overlap opens output -> release;
// in between the middle position holds the pressure (leakage only). F_spring0 = c_m i0 + F_pre
// (eq. 2.1) is the spring force at x = 0, so with F_spring = k_s x for the extra compression
// the plunger balance (eq. 2.2 with the preload of eq. 2.3) is
//   m v' = c_m i + F_pre − Po A_slider + F_Bernoulli − k_s x − (c_m i0 + F_pre) − F_friction
// and at rest at the metering edge Po A_slider = c_m (i − i0)  (eq. 2.4).
#ifndef AMTCAL_PLANT_PRESSURE_CONTROL_VALVE_HPP
#define AMTCAL_PLANT_PRESSURE_CONTROL_VALVE_HPP

#include "amtcal/plant/end_stop.hpp"

namespace amtcal::plant {

struct PcvParams {
  // Table A.2.
  double preload_force_N = 3.0;          ///< F_pre
  double converter_constant_N_A = 5.8;   ///< c_m
  double plunger_mass_kg = 0.021;        ///< m_plgr
  double slider_area_m2 = 3.0e-6;        ///< A_slider
  double coil_inductance_H = 0.01;       ///< L_coil (constant: dL/dx = 0, so F_mag = c_m i)
  double discharge_coefficient = 0.61;   ///< C_d
  double velocity_coefficient = 0.98;    ///< C_v
  double spring_stiffness_N_m = 3000.0;  ///< k_s
  double fluid_density_kg_m3 = 830.0;    ///< rho
  double bulk_modulus_Pa = 1200.0e6;     ///< K_c
  // SPEC §3.3 / §3.9 (not tabulated in the thesis).
  double coil_resistance_Ohm = 5.0;  ///< assumed 5 Ohm: 2.7 A at 13.5 V, tau = L/R = 2 ms
  double null_current_A = 0.6;       ///< i0: zero output below ~600 mA (Fig. 2.7)
  /// Metering edges: a notch (width notch_width_m, depth notch_depth_m) in front of the full
  /// circumference (SPEC §3.9: pi·d, d = 5 mm). Orifice area = notch_width·y for an opening
  /// y < notch_depth, then notch area + pi d (y − notch_depth). Assumed: the notch keeps the
  /// flow gain at the regulating point low enough for the plunger/chamber pressure loop to be
  /// stable with moderate damping (with the full circumference at the null it needs
  /// F_prop ≈ 600 N·s/m), the full circumference gives the flow for fast sleeve strokes.
  double metering_diameter_m = 5.0e-3;
  double notch_width_m = 1.0e-3;
  double notch_depth_m = 0.1e-3;
  double release_overlap_m = 0.02e-3;  ///< dead band of the release edge (assumed 0.02 mm; SPEC's 0.1 mm makes the
                                       ///< valve limit-cycle in that band)
  double jet_angle_rad = 1.2043;       ///< theta_d = theta_f = 69 deg, the classic spool-valve jet angle (assumed)
  double coulomb_friction_N = 0.05;    ///< F_coulomb, assumed small: the valve is dithered (F_stribeck = 0, §2.1.1)
  double viscous_friction_N_s_m =
      100.0;  ///< F_prop = c v; assumed (hydraulic damping of the sensing chamber), sets Fig. 2.7's settling
  double friction_sign_speed_m_s = 1.0e-3;  ///< smooth sign of the Coulomb term (dither smooths stick-slip)
  EndStops stops{-0.45e-3, 0.6e-3};  ///< plunger travel limits (assumed): rest stop with the release port wide open
  double chamber_leakage_m3_s_Pa =
      8.0e-13;  ///< output chamber / cylinder clearance leakage (assumed, 0.1 l/min at 20 bar); damps the pressure loop
  double flow_regularization_Pa = 2.0e3;  ///< sqrt(|dp|) smoothed below ~0.02 bar (keeps the Jacobian finite)
};

struct PcvState {
  double current_A = 0.0;
  double position_m = 0.0;
  double velocity_m_s = 0.0;
  double output_pressure_Pa = 0.0;  ///< Po, gauge
};

struct PcvInputs {
  double coil_voltage_V = 0.0;
  double supply_pressure_Pa = 0.0;        ///< Ps
  double tank_pressure_Pa = 0.0;          ///< Pr
  double chamber_volume_m3 = 1.0e-6;      ///< V0 + A x of the chamber the output port feeds
  double chamber_volume_rate_m3_s = 0.0;  ///< A v of that chamber's piston
};

struct PcvFlows {
  double from_supply_m3_s = 0.0;  ///< eq. 2.5, left branch (>= 0, drawn from the accumulator)
  double to_release_m3_s = 0.0;   ///< eq. 2.5, right branch (>= 0, to tank)
  double chamber_leakage_m3_s = 0.0;
};

/// Orifice areas A_f(x) (supply -> output) and A_d(x) (output -> release).
double pcv_supply_area_m2(const PcvParams& p, double position_m);
double pcv_release_area_m2(const PcvParams& p, double position_m);
/// Flows of eq. 2.5 and the chamber leakage.
PcvFlows pcv_flows(const PcvParams& p, const PcvState& x, const PcvInputs& u);
/// Bernoulli (flow) force of eq. 2.2, positive towards the supply side.
double pcv_bernoulli_force_N(const PcvParams& p, const PcvState& x, const PcvInputs& u);
/// Net force on the plunger (everything of eq. 2.2 except the stops), positive towards supply.
double pcv_net_force_N(const PcvParams& p, const PcvState& x, const PcvInputs& u);
/// Steady-state output pressure of eq. 2.4 for a current: max(0, c_m (i − i0) / A_slider).
double pcv_steady_pressure_Pa(const PcvParams& p, double current_A);
/// Effective bulk modulus: K_c, falling smoothly below −0.7 bar gauge (the chamber cavitates
/// instead of reaching negative absolute pressure) to a floor of 1e-2 K_c, so that a pressure
/// error of the solver's tolerance never stands for a large void (docs/MODEL.md §2.2).
double effective_bulk_modulus_Pa(double bulk_modulus_Pa, double pressure_Pa);
/// Signed orifice flow Cd A sqrt(2 |dp| / rho) sign(dp) with a smooth square root near dp = 0.
double orifice_flow_m3_s(double discharge_coefficient, double area_m2, double dp_Pa, double density_kg_m3,
                         double regularization_Pa);

/// Time derivative of the PCV state: coil, plunger (held at a stop when the mode says so) and
/// output-chamber pressure (eq. 2.12 form: Po' = K/V (q_in − q_out − V')).
PcvState pcv_derivative(const PcvParams& p, StopMode stop, const PcvState& x, const PcvInputs& u);
/// The same from pcv_net_force_N(p, x, u) and pcv_flows(p, x, u) already computed at (x, u)
/// (the plant needs both anyway: evaluating them once per right-hand side).
PcvState pcv_derivative(const PcvParams& p, StopMode stop, const PcvState& x, const PcvInputs& u, double net_force_N,
                        const PcvFlows& flows);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PRESSURE_CONTROL_VALVE_HPP
