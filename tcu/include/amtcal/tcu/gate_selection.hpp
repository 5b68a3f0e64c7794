// Valve schedule of the 5-speed AMT (thesis Table 2.1): switch valves SV1/SV2 select the gate,
// PCV1 pushes the shift piston towards 2nd/4th, PCV2 towards 1st/3rd/5th/R.
//
//   gear | SV1 | SV2 | PCV1 | PCV2
//   N    |  -  |  -  |  -   |  -
//   1    |  -  |  -  |  -   |  +
//   2    |  -  |  -  |  +   |  -
//   3    |  +  |  +  |  -   |  +
//   4    |  +  |  +  |  +   |  -
//   5    |  -  |  +  |  -   |  +
//   R    |  +  |  -  |  -   |  +
#ifndef AMTCAL_TCU_GATE_SELECTION_HPP
#define AMTCAL_TCU_GATE_SELECTION_HPP

#include <cstdint>

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

enum class ShiftValve : uint8_t { None = 0U, Pcv1 = 1U, Pcv2 = 2U };

struct GateValves {
  bool sv1_on;
  bool sv2_on;
  ShiftValve pushing_valve;  ///< the PCV that moves the sleeve into the gear
};

inline constexpr GateValves kGateValves[kGearCount] = {
    {false, false, ShiftValve::None},  // N
    {false, false, ShiftValve::Pcv2},  // 1
    {false, false, ShiftValve::Pcv1},  // 2
    {true, true, ShiftValve::Pcv2},    // 3
    {true, true, ShiftValve::Pcv1},    // 4
    {false, true, ShiftValve::Pcv2},   // 5
    {true, false, ShiftValve::Pcv2},   // R
};

constexpr GateValves gate_valves(Gear g) {
  const uint32_t i = static_cast<uint32_t>(g);
  return (i < kGearCount) ? kGateValves[i] : kGateValves[0];
}

/// True when going from one gear to the other needs the switch valves to change.
constexpr bool gate_changes(Gear from, Gear to) {
  return (gate_valves(from).sv1_on != gate_valves(to).sv1_on) || (gate_valves(from).sv2_on != gate_valves(to).sv2_on);
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_GATE_SELECTION_HPP
