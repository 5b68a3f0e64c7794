#include "amtcal/bus/can_status.hpp"

#include <cerrno>
#include <cstring>

namespace amtcal::bus {

const char* to_string(CanErrorCode code) {
  switch (code) {
    case CanErrorCode::None:
      return "ok";
    case CanErrorCode::Timeout:
      return "timeout";
    case CanErrorCode::NoCanSupport:
      return "no CAN support";
    case CanErrorCode::NoSuchInterface:
      return "no such interface";
    case CanErrorCode::InterfaceDown:
      return "interface down";
    case CanErrorCode::BusOff:
      return "bus-off";
    case CanErrorCode::ControllerError:
      return "controller error";
    case CanErrorCode::TxBufferFull:
      return "transmit buffer full";
    case CanErrorCode::FdNotSupported:
      return "CAN FD not supported";
    case CanErrorCode::BadFrame:
      return "bad frame";
    case CanErrorCode::Closed:
      return "closed";
    case CanErrorCode::System:
      return "system error";
  }
  return "unknown";
}

CanStatus can_status_from_errno(const std::string& what, int err) {
  const std::string detail = what + ": " + std::strerror(err);
  switch (err) {
    case EAFNOSUPPORT:
      return {CanErrorCode::NoCanSupport,
              what + ": this kernel has no CAN support (socket(PF_CAN) gives EAFNOSUPPORT; load can, can_raw, vcan)"};
    case ENODEV:
    case ENXIO:
      return {CanErrorCode::NoSuchInterface, what + ": no such CAN interface"};
    case ENETDOWN:
      return {CanErrorCode::InterfaceDown, what + ": interface is down (ip link set up <if>)"};
    case ENOBUFS:
      return {CanErrorCode::TxBufferFull, what + ": transmit queue full (" + std::strerror(err) + ")"};
    case EAGAIN:
      return {CanErrorCode::Timeout, detail};
    case EPIPE:
    case ECONNRESET:
      return {CanErrorCode::Closed, what + ": peer closed the channel"};
    default:
      return {CanErrorCode::System, detail};
  }
}

}  // namespace amtcal::bus
