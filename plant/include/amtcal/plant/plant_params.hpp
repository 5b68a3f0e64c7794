// The complete parameter set of the plant. The defaults of every component's params struct are
// the Lupo FSI AMT values, each with its source next to it (thesis table / equation, SPEC §3.9,
// or "assumed" with the reason); docs/MODEL.md lists them. lupo_amt_parameters() returns that set.
#ifndef AMTCAL_PLANT_PLANT_PARAMS_HPP
#define AMTCAL_PLANT_PLANT_PARAMS_HPP

#include "amtcal/plant/clutch_actuator.hpp"
#include "amtcal/plant/clutch_characteristics.hpp"
#include "amtcal/plant/driveline.hpp"
#include "amtcal/plant/gate_selection.hpp"
#include "amtcal/plant/gearbox.hpp"
#include "amtcal/plant/hydraulic_supply.hpp"
#include "amtcal/plant/pressure_control_valve.hpp"
#include "amtcal/plant/seat_filter.hpp"
#include "amtcal/plant/shift_actuator.hpp"
#include "amtcal/plant/sundials_integrator.hpp"

namespace amtcal::plant {

struct SolverParams {
  double relative_tolerance = 1e-4;  ///< thesis: DASSL with tolerance 1e-4 (SPEC §3.7)
  /// CVODE re-factors I − gamma J when gamma changed by more than this fraction (CVODE default 0.3).
  double delta_gamma_max_lsetup = 0.3;
  int max_order = 5;                               ///< BDF order limit (CVODE default)
  long jacobian_eval_frequency = 51;               ///< max steps between Jacobians (CVODE default)
  long lsetup_frequency = 20;                      ///< max steps between linear-solver setups (CVODE default)
  double nonlinear_convergence_coefficient = 0.1;  ///< CVODE default
  /// Factor on every state's absolute tolerance (PlantModel's per-state values, in the state's unit).
  double absolute_tolerance_scale = 1.0;
  int max_events_per_advance = 200;  ///< more mode changes than this in one call = chattering -> error
  double max_advance_s = 10.0;       ///< longest dt one advance() accepts
  /// What happens when the inputs of an advance() differ from the previous call's:
  /// Reinitialize - CVodeReInit at the input step (BDF restarts at order 1: exact treatment of
  ///                the discontinuity, costs a new Jacobian and small first steps every ms);
  /// Continue     - integrate on across the step with the stop time at the step (inputs enter
  ///                only through first-order lags: coil currents, switch valves; the states stay
  ///                continuous and the local error test catches the kink). Mode changes and
  ///                restore() always re-initialize. See docs/MODEL.md for the measured difference.
  enum class InputChange { Reinitialize, Continue };
  InputChange input_change = InputChange::Continue;
  /// Integrator (docs/MODEL.md §3, §7): CVODE BDF (default: fewest instructions per simulated
  /// ms) or an ARKODE (E)SDIRK method with this table (a one-step method, no history across the
  /// 1 ms input steps; it met the tight reference better with the former two-sided SMSC, whose
  /// ring lift-offs made the shift ill-conditioned, and does not with the one-sided one).
  IntegrationMethod method = IntegrationMethod::CvodeBdf;
  int dirk_table = 104;  ///< ARKODE_ARK324L2SA_DIRK_4_2_3 (see IntegratorOptions::dirk_table)
};

struct PlantParams {
  HydraulicSupplyParams supply;
  PcvParams pcv1;
  PcvParams pcv2;
  GateSelectionParams gate;
  ShiftActuatorParams shift;
  GearboxParams gearbox;
  ClutchActuatorParams clutch_actuator;
  ClutchParams clutch;
  DrivelineParams driveline;
  SeatFilterParams seat;
  SolverParams solver;
};

/// r_v / i_0: metres of road per radian of the gearbox output shaft. With a stiff driveline the
/// vehicle accelerates by this times the output shaft's angular acceleration (how the thesis's
/// bench derives its acceleration, §6.2.2; calib's output-speed acceleration source).
inline double output_speed_to_road_m_rad(const PlantParams& p) {
  return p.driveline.vehicle.tyre_dynamic_radius_m / p.gearbox.final_drive_ratio;
}

/// The default Lupo FSI AMT parameter set.
inline PlantParams lupo_amt_parameters() { return PlantParams{}; }

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PLANT_PARAMS_HPP
