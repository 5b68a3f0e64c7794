#include "amtcal/bus/seqpacket_can_channel.hpp"

#include <sys/socket.h>

#include <cerrno>

#include "amtcal/bus/fd_can_io.hpp"

namespace amtcal::bus {

SeqpacketCanChannel::Pair SeqpacketCanChannel::make_pair(bool fd_enabled) {
  Pair p;
  int fds[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds) < 0) {
    p.status = can_status_from_errno("socketpair(AF_UNIX, SOCK_SEQPACKET)", errno);
    return p;
  }
  p.a.reset(new SeqpacketCanChannel(UniqueFd(fds[0]), fd_enabled));
  p.b.reset(new SeqpacketCanChannel(UniqueFd(fds[1]), fd_enabled));
  return p;
}

CanStatus SeqpacketCanChannel::write(const CanWireFrame& frame, std::chrono::milliseconds timeout) {
  return fd_write_frame(fd_.get(), "socketpair", fd_enabled_, frame, timeout);
}

CanStatus SeqpacketCanChannel::read(CanWireFrame& frame, std::chrono::milliseconds timeout) {
  return fd_read_frame(fd_.get(), "socketpair", frame, timeout);
}

}  // namespace amtcal::bus
