// Safe reactions to diagnosed faults, escalating in a fixed order:
//   RetryShift -> PreviousGear -> HoldGear (shift inhibit) -> LimpHome -> ClutchOpenNeutral.
// Each event has a first reaction and a last one; every further qualified failure of the
// same event in one operation cycle moves it one level up (a shift timeout: retry once, then
// back to the previous gear, then hold, then limp home, then neutral). The requested level
// is the highest over all active events. The effective level applies the context rules:
//  * LimpHome engages the limp-home gear (the launch gear at or below low_speed_kmh) only if
//    the engine speed in it stays at or below max_engine_speed_rpm at the present speed;
//    otherwise the gear is held (never an over-rev).
//  * ClutchOpenNeutral opens the clutch and selects neutral only at or below low_speed_kmh;
//    faster, the reaction degrades to LimpHome (or HoldGear) until the car has slowed down.
//  * If an active event blocks shifting (position sensor, valve, pressure faults), LimpHome
//    degrades to HoldGear; should the engine then over-speed in the held gear, the clutch
//    opens (the only way left to protect it).
#ifndef AMTCAL_TCU_FAULT_REACTION_HPP
#define AMTCAL_TCU_FAULT_REACTION_HPP

#include <cstdint>

#include "amtcal/tcu/dem.hpp"
#include "amtcal/tcu/diagnostic_events.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

enum class FaultReaction : uint8_t {
  None = 0U,
  RetryShift = 1U,         ///< repeat the failed shift (bounded: once)
  PreviousGear = 2U,       ///< abort the shift and re-engage the gear it started from
  HoldGear = 3U,           ///< shift inhibit: stay in the engaged gear
  LimpHome = 4U,           ///< go to the limp-home gear, then hold it
  ClutchOpenNeutral = 5U,  ///< open the clutch, select neutral (at low speed only)
};

}  // namespace tcu
}  // namespace amtcal

// struct FaultReactionEventParams (per event), struct FaultReactionParams and constexpr
// default_fault_reaction_params() (the reaction table of docs/DIAGNOSTICS.md), generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/fault_reaction_event_params_struct.hpp"
#include "amtcal/tcu/schema/fault_reaction_params_struct.hpp"
#include "amtcal/tcu/schema/reaction_defaults.hpp"

namespace amtcal {
namespace tcu {

struct FaultReactionState {
  uint8_t failures_this_cycle[kDemEventCount];  ///< qualified failures (testFailed 0 -> 1)
  bool was_failed[kDemEventCount];
};

struct FaultReactionOutput {
  FaultReaction requested;  ///< highest level of the active events
  FaultReaction effective;  ///< what is applied after the context rules
  bool shift_permitted;     ///< the strategy may change gear
  bool retry_shift;         ///< the state machine may repeat the failed shift
  bool return_to_previous_gear;
  bool force_gear;  ///< forced_gear overrides the strategy
  Gear forced_gear;
  bool open_clutch;
  bool shift_actuator_usable;  ///< false: no shift may be executed at all, not even the
                               ///< strategy's over-speed upshift (then open_clutch protects)
  bool warning_lamp;
};

void fault_reaction_init(FaultReactionState& state);

/// Call after the DEM has processed this step's reports.
FaultReactionOutput fault_reaction_step(FaultReactionState& state, const FaultReactionParams& params,
                                        const DemState& dem, float vehicle_speed_kmh, Gear engaged_gear);

/// With dem_restart_operation_cycle: escalation starts over.
void fault_reaction_restart_operation_cycle(FaultReactionState& state);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_FAULT_REACTION_HPP
