// Frame read/write on a file descriptor that carries one can_frame / canfd_frame per
// datagram: a raw CAN socket or a SOCK_SEQPACKET socketpair. Waits with poll(2).
#ifndef AMTCAL_BUS_FD_CAN_IO_HPP
#define AMTCAL_BUS_FD_CAN_IO_HPP

#include <chrono>
#include <string>

#include "amtcal/bus/can_status.hpp"
#include "amtcal/bus/can_wire_frame.hpp"

namespace amtcal::bus {

/// `name` appears in messages ("vcan0", "socketpair"). An FD frame with fd_enabled false
/// is FdNotSupported; a classic frame goes out as a 16-byte can_frame.
CanStatus fd_write_frame(int fd, const std::string& name, bool fd_enabled, const CanWireFrame& frame,
                         std::chrono::milliseconds timeout);

/// One datagram. Error frames (CAN_ERR_FLAG) become BusOff or ControllerError with the
/// frame in `frame`; a datagram of the wrong size becomes BadFrame (and is consumed).
CanStatus fd_read_frame(int fd, const std::string& name, CanWireFrame& frame, std::chrono::milliseconds timeout);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_FD_CAN_IO_HPP
