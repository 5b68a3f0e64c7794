// A frame as it travels on a Linux CAN channel — classic or FD — and the conversions
// between linux/can.h's can_frame / canfd_frame, this frame, and the TCU's tcu::CanFrame.
#ifndef AMTCAL_BUS_CAN_WIRE_FRAME_HPP
#define AMTCAL_BUS_CAN_WIRE_FRAME_HPP

#include <linux/can.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "amtcal/bus/can_status.hpp"
#include "amtcal/tcu/can_frame.hpp"

namespace amtcal::bus {

struct CanWireFrame {
  canid_t can_id = 0;    ///< Linux layout: identifier | CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG
  uint8_t len = 0;       ///< payload bytes: 0..8 classic, one of 0..8,12,16,20,24,32,48,64 FD
  bool fd = false;       ///< CAN FD frame (canfd_frame on the wire)
  uint8_t fd_flags = 0;  ///< CANFD_BRS, CANFD_ESI
  std::array<uint8_t, CANFD_MAX_DLEN> data{};
};

/// CAN FD's valid payload lengths (DLC 0..15 -> 0..8, 12, 16, 20, 24, 32, 48, 64).
bool is_valid_fd_length(uint8_t len);

/// Fills a linux frame; BadFrame for a length the frame type cannot carry.
CanStatus to_linux(const CanWireFrame& in, struct can_frame& out);
CanStatus to_linux(const CanWireFrame& in, struct canfd_frame& out);

/// Parses a datagram as read from a raw CAN socket: CAN_MTU bytes = can_frame, CANFD_MTU
/// bytes = canfd_frame; anything else, or a length field out of range, is BadFrame.
CanStatus from_linux_datagram(const uint8_t* bytes, std::size_t size, CanWireFrame& out);

/// Why a frame from the bus cannot go to the TCU (the TCU's bus is classic 11-bit CAN).
enum class TcuFrameReject { None = 0, ErrorFrame, RemoteFrame, ExtendedId, FdFrame, LengthOver8 };

/// The frame for the TCU's can_rx; a reject leaves `out` untouched. Identifier and DLC
/// are taken as they are: unknown identifiers and wrong DLCs are can_rx's to count.
TcuFrameReject to_tcu(const CanWireFrame& in, tcu::CanFrame& out);

/// A classic 11-bit data frame carrying the TCU's frame (DLC clamped to 8).
CanWireFrame from_tcu(const tcu::CanFrame& in);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_CAN_WIRE_FRAME_HPP
