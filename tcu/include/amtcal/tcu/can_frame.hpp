// A classic CAN frame as the board-support layer hands it over: identifier, DLC, payload.
#ifndef AMTCAL_TCU_CAN_FRAME_HPP
#define AMTCAL_TCU_CAN_FRAME_HPP

#include <cstdint>

#include "amtcal/tcu/can_messages.hpp"

namespace amtcal {
namespace tcu {

struct CanFrame {
  uint32_t id;  ///< 11-bit identifier
  uint8_t dlc;  ///< 0..8
  uint8_t data[kCanMaxDlc];
};

/// An all-zero frame with the message's identifier and DLC.
constexpr CanFrame can_frame_for(CanMessage message) {
  return CanFrame{can_message(message).can_id, can_message(message).dlc, {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U}};
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CAN_FRAME_HPP
