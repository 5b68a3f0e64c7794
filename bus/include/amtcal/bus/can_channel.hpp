// A bidirectional CAN channel: what a node loop reads frames from and writes frames to.
// Implementations: SocketCanChannel (a raw CAN socket), SeqpacketCanChannel (one end of
// socketpair(AF_UNIX, SOCK_SEQPACKET) carrying can_frame / canfd_frame datagrams, the same
// fd code as the socket) and MemoryCanChannel (an in-memory queue pair). None throws.
#ifndef AMTCAL_BUS_CAN_CHANNEL_HPP
#define AMTCAL_BUS_CAN_CHANNEL_HPP

#include <chrono>

#include "amtcal/bus/can_status.hpp"
#include "amtcal/bus/can_wire_frame.hpp"

namespace amtcal::bus {

class CanChannel {
 public:
  virtual ~CanChannel() = default;
  CanChannel() = default;
  CanChannel(const CanChannel&) = delete;
  CanChannel& operator=(const CanChannel&) = delete;

  /// Waits at most `timeout` (0 = do not wait) for room, then sends one frame.
  virtual CanStatus write(const CanWireFrame& frame, std::chrono::milliseconds timeout) = 0;
  /// Waits at most `timeout` (0 = poll) for one frame. Timeout when none arrived.
  virtual CanStatus read(CanWireFrame& frame, std::chrono::milliseconds timeout) = 0;
  /// Whether CAN FD frames may be written.
  virtual bool fd_enabled() const = 0;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_CAN_CHANNEL_HPP
