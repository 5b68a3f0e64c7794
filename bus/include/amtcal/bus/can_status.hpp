// The result of every CAN channel operation: an error code a node loop can branch on and a
// message a person can act on. Channels never throw; a node loop never sees an exception.
#ifndef AMTCAL_BUS_CAN_STATUS_HPP
#define AMTCAL_BUS_CAN_STATUS_HPP

#include <string>

namespace amtcal::bus {

enum class CanErrorCode {
  None = 0,
  Timeout,          ///< nothing to read / no room to write within the timeout
  NoCanSupport,     ///< socket(PF_CAN) failed with EAFNOSUPPORT: the kernel has no CAN
  NoSuchInterface,  ///< ENODEV: no interface of that name
  InterfaceDown,    ///< IFF_UP clear or ENETDOWN
  BusOff,           ///< the controller reported bus-off (error frame CAN_ERR_BUSOFF)
  ControllerError,  ///< another error frame (controller, protocol, transceiver problems)
  TxBufferFull,     ///< ENOBUFS: the interface's transmit queue is full
  FdNotSupported,   ///< CAN FD frame on a channel or interface without CAN FD
  BadFrame,         ///< a datagram that is not a can_frame / canfd_frame, or an invalid length
  Closed,           ///< the peer closed the channel
  System,           ///< any other system error (errno in the message)
};

struct CanStatus {
  CanErrorCode code = CanErrorCode::None;
  std::string message;  ///< empty when ok

  bool ok() const { return code == CanErrorCode::None; }
  static CanStatus success() { return CanStatus{}; }
};

/// The status for a failed system call: `what` names the operation and interface
/// ("bind vcan0"), err is errno. EAFNOSUPPORT reads "this kernel has no CAN support".
CanStatus can_status_from_errno(const std::string& what, int err);

const char* to_string(CanErrorCode code);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_CAN_STATUS_HPP
