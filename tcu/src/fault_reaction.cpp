#include "amtcal/tcu/fault_reaction.hpp"

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint8_t kCountMax = 0xFFU;

uint32_t level(FaultReaction r) { return static_cast<uint32_t>(static_cast<uint8_t>(r)); }

FaultReaction escalated(const FaultReactionEventParams& p, uint8_t failures) {
  const uint32_t steps = (failures > 0U) ? (static_cast<uint32_t>(failures) - 1U) : 0U;
  const uint32_t first = level(p.first);
  const uint32_t last = level(p.last);
  const uint32_t l = ((first + steps) > last) ? last : (first + steps);
  return static_cast<FaultReaction>(static_cast<uint8_t>(l));
}

}  // namespace

void fault_reaction_init(FaultReactionState& state) { fault_reaction_restart_operation_cycle(state); }

void fault_reaction_restart_operation_cycle(FaultReactionState& state) {
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    state.failures_this_cycle[i] = 0U;
    state.was_failed[i] = false;
  }
}

FaultReactionOutput fault_reaction_step(FaultReactionState& state, const FaultReactionParams& params,
                                        const DemState& dem, float vehicle_speed_kmh, Gear engaged_gear) {
  uint32_t requested = 0U;
  bool shift_blocked = false;
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    const uint8_t status = dem.event[i].status;
    const bool failed = (status & kDtcTestFailed) != 0U;
    if (failed && !state.was_failed[i] && (state.failures_this_cycle[i] < kCountMax)) {
      ++state.failures_this_cycle[i];
    }
    state.was_failed[i] = failed;
    const FaultReactionEventParams& p = params.event[i];
    const bool active = failed || (p.latched && ((status & kDtcTestFailedThisOperationCycle) != 0U));
    if (active) {
      const uint32_t l = level(escalated(p, state.failures_this_cycle[i]));
      requested = (l > requested) ? l : requested;
      shift_blocked = shift_blocked || p.blocks_shifting;
    }
  }

  FaultReactionOutput out{};
  out.requested = static_cast<FaultReaction>(static_cast<uint8_t>(requested));
  out.warning_lamp = dem_warning_indicator(dem);
  out.forced_gear = engaged_gear;
  const float v_kmh = abs_f(finite_or(vehicle_speed_kmh, 0.0F));
  const bool engine_overspeed = input_speed_rpm_in_gear(engaged_gear, v_kmh) > params.max_engine_speed_rpm;

  FaultReaction effective = out.requested;
  if ((effective == FaultReaction::ClutchOpenNeutral) && (v_kmh > params.low_speed_kmh)) {
    effective = FaultReaction::LimpHome;  // not yet: too fast to let the car roll in neutral
  }
  if ((effective == FaultReaction::LimpHome) && shift_blocked) {
    effective = FaultReaction::HoldGear;
  }
  const Gear limp_gear = (v_kmh <= params.low_speed_kmh) ? params.limp_home_launch_gear : params.limp_home_gear;
  if ((effective == FaultReaction::LimpHome) &&
      (input_speed_rpm_in_gear(limp_gear, v_kmh) > params.max_engine_speed_rpm)) {
    effective = FaultReaction::HoldGear;  // the limp-home gear would over-rev: hold until slower
  }

  switch (effective) {
    case FaultReaction::None:
      out.shift_permitted = true;
      break;
    case FaultReaction::RetryShift:
      out.shift_permitted = true;
      out.retry_shift = true;
      break;
    case FaultReaction::PreviousGear:
      out.shift_permitted = false;
      out.return_to_previous_gear = true;
      break;
    case FaultReaction::HoldGear:
      out.shift_permitted = false;
      break;
    case FaultReaction::LimpHome:
      out.shift_permitted = false;
      out.force_gear = true;
      out.forced_gear = limp_gear;
      break;
    case FaultReaction::ClutchOpenNeutral:
    default:
      out.shift_permitted = false;
      out.open_clutch = true;
      out.force_gear = !shift_blocked;  // neutral needs a working shift actuator
      out.forced_gear = shift_blocked ? engaged_gear : Gear::Neutral;
      break;
  }
  if (shift_blocked && engine_overspeed) {
    out.open_clutch = true;  // the held gear would over-rev and no upshift is possible
  }
  out.shift_actuator_usable = !shift_blocked;
  out.effective = effective;
  return out;
}

}  // namespace tcu
}  // namespace amtcal
