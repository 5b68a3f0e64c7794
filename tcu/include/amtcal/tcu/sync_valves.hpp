// Which pressure control valve shifts which gear (thesis Table 2.1) and how a position
// controller's two one-sided commands become the two valve current targets (Fig. 3.6):
// PCV1 pushes towards 2nd/4th, PCV2 towards 1st/3rd/5th/R; a valve only pushes, so each
// command is clipped to [0, inf) and added to the valve's opening current i0 (zero output
// pressure below it, SPEC §3.3), then limited to the valve's maximum current.
#ifndef AMTCAL_TCU_SYNC_VALVES_HPP
#define AMTCAL_TCU_SYNC_VALVES_HPP

#include <cstdint>

#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

enum class ValveChannel : uint8_t { Pcv1 = 0U, Pcv2 = 1U };

/// Table 2.1: PCV1 for 2nd/4th, PCV2 for 1st/3rd/5th/R. Neutral has no main valve; PCV2 is
/// returned so the caller always gets a valid channel (it chooses the direction itself).
constexpr ValveChannel main_valve_for_gear(Gear gear) {
  return ((gear == Gear::Second) || (gear == Gear::Fourth)) ? ValveChannel::Pcv1 : ValveChannel::Pcv2;
}

constexpr ValveChannel opposite_valve(ValveChannel v) {
  return (v == ValveChannel::Pcv1) ? ValveChannel::Pcv2 : ValveChannel::Pcv1;
}

/// Sign of the position change (sensor frame) when valve v pushes.
constexpr float valve_direction(ValveChannel v, bool pcv1_increases_position) {
  const float pcv1 = pcv1_increases_position ? 1.0F : -1.0F;
  return (v == ValveChannel::Pcv1) ? pcv1 : -pcv1;
}

}  // namespace tcu
}  // namespace amtcal

// struct SyncValveParams, generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/sync_valve_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct SyncValveCurrents {
  float pcv1_A;
  float pcv2_A;
};

/// Fig. 3.6 output stage: main_A and opposite_A are the commands above i0 (clipped at 0).
SyncValveCurrents compose_valve_currents(const SyncValveParams& params, ValveChannel main, float main_A,
                                         float opposite_A);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SYNC_VALVES_HPP
