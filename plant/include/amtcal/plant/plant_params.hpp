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

namespace amtcal::plant {

struct SolverParams {
  double relative_tolerance = 1e-4;  ///< thesis: DASSL with tolerance 1e-4 (SPEC §3.7)
  int max_events_per_advance = 200;  ///< more mode changes than this in one call = chattering -> error
  double max_advance_s = 10.0;       ///< longest dt one advance() accepts
  /// Re-initialize CVODE only when the inputs differ from the previous call's (always after a
  /// mode change or restore). false: re-initialize at every call.
  bool reinit_only_on_input_change = true;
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

/// The default Lupo FSI AMT parameter set.
inline PlantParams lupo_amt_parameters() { return PlantParams{}; }

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PLANT_PARAMS_HPP
