// The four kinds of gear change (thesis §4.3): power (engine pulling) or overrun (coasting),
// up or down. Shared by the shift strategy, the state machine and the trajectory maps.
#ifndef AMTCAL_TCU_SHIFT_KIND_HPP
#define AMTCAL_TCU_SHIFT_KIND_HPP

#include <cstdint>

namespace amtcal {
namespace tcu {

enum class ShiftKind : uint8_t {
  None = 0U,  ///< no change, or a change that involves neutral or reverse (engage / disengage)
  PowerUpshift = 1U,
  OverrunUpshift = 2U,
  PowerDownshift = 3U,
  OverrunDownshift = 4U
};

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SHIFT_KIND_HPP
