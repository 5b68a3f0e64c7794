// A classic CAN frame as the board-support layer hands it over: identifier, DLC, payload.
// Plain data, so that the I/O structs (tcu_io.hpp) carry frames without the message tables,
// the signal codec or E2E; can_frame_for() is in can_messages.hpp.
#ifndef AMTCAL_TCU_CAN_FRAME_HPP
#define AMTCAL_TCU_CAN_FRAME_HPP

#include <cstdint>

namespace amtcal {
namespace tcu {

constexpr uint32_t kCanMaxDlc = 8U;  ///< classic CAN

struct CanFrame {
  uint32_t id;  ///< 11-bit identifier
  uint8_t dlc;  ///< 0..8
  uint8_t data[kCanMaxDlc];
};

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CAN_FRAME_HPP
