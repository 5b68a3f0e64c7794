#include "amtcal/bus/can_wire_frame.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace amtcal::bus {

bool is_valid_fd_length(uint8_t len) {
  if (len <= CAN_MAX_DLEN) return true;
  switch (len) {
    case 12:
    case 16:
    case 20:
    case 24:
    case 32:
    case 48:
    case 64:
      return true;
    default:
      return false;
  }
}

CanStatus to_linux(const CanWireFrame& in, struct can_frame& out) {
  if (in.fd || in.len > CAN_MAX_DLEN) {
    return {CanErrorCode::BadFrame, "frame of " + std::to_string(in.len) + " bytes is not a classic CAN frame"};
  }
  std::memset(&out, 0, sizeof out);
  out.can_id = in.can_id;
  out.len = in.len;
  std::copy_n(in.data.begin(), in.len, out.data);
  return CanStatus::success();
}

CanStatus to_linux(const CanWireFrame& in, struct canfd_frame& out) {
  if (!is_valid_fd_length(in.len)) {
    return {CanErrorCode::BadFrame, std::to_string(in.len) + " bytes is not a CAN FD payload length"};
  }
  std::memset(&out, 0, sizeof out);
  out.can_id = in.can_id;
  out.len = in.len;
  out.flags = in.fd_flags;
  std::copy_n(in.data.begin(), in.len, out.data);
  return CanStatus::success();
}

CanStatus from_linux_datagram(const uint8_t* bytes, std::size_t size, CanWireFrame& out) {
  CanWireFrame f;
  if (size == CAN_MTU) {
    struct can_frame c;
    std::memcpy(&c, bytes, sizeof c);
    if (c.len > CAN_MAX_DLEN) return {CanErrorCode::BadFrame, "can_frame with length " + std::to_string(c.len)};
    f.can_id = c.can_id;
    f.len = c.len;
    f.fd = false;
    std::copy_n(c.data, c.len, f.data.begin());
  } else if (size == CANFD_MTU) {
    struct canfd_frame c;
    std::memcpy(&c, bytes, sizeof c);
    if (!is_valid_fd_length(c.len)) return {CanErrorCode::BadFrame, "canfd_frame with length " + std::to_string(c.len)};
    f.can_id = c.can_id;
    f.len = c.len;
    f.fd = true;
    f.fd_flags = c.flags;
    std::copy_n(c.data, c.len, f.data.begin());
  } else {
    return {CanErrorCode::BadFrame, "datagram of " + std::to_string(size) + " bytes is neither a can_frame (" +
                                        std::to_string(CAN_MTU) + ") nor a canfd_frame (" + std::to_string(CANFD_MTU) +
                                        ")"};
  }
  out = f;
  return CanStatus::success();
}

TcuFrameReject to_tcu(const CanWireFrame& in, tcu::CanFrame& out) {
  if ((in.can_id & CAN_ERR_FLAG) != 0U) return TcuFrameReject::ErrorFrame;
  if ((in.can_id & CAN_RTR_FLAG) != 0U) return TcuFrameReject::RemoteFrame;
  if ((in.can_id & CAN_EFF_FLAG) != 0U) return TcuFrameReject::ExtendedId;
  if (in.fd) return TcuFrameReject::FdFrame;
  if (in.len > tcu::kCanMaxDlc) return TcuFrameReject::LengthOver8;
  tcu::CanFrame f{};
  f.id = in.can_id & CAN_SFF_MASK;
  f.dlc = in.len;
  std::copy_n(in.data.begin(), in.len, f.data);
  out = f;
  return TcuFrameReject::None;
}

CanWireFrame from_tcu(const tcu::CanFrame& in) {
  CanWireFrame f;
  f.can_id = in.id & CAN_SFF_MASK;
  f.len = std::min<uint8_t>(in.dlc, tcu::kCanMaxDlc);
  f.fd = false;
  std::copy_n(in.data, f.len, f.data.begin());
  return f;
}

}  // namespace amtcal::bus
