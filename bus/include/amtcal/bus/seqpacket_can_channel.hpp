// Two connected CAN channels over socketpair(AF_UNIX, SOCK_SEQPACKET): each datagram is
// one can_frame or canfd_frame, exactly as a raw CAN socket delivers them, so the fd
// read/write code of SocketCanChannel runs on real descriptors without kernel CAN support.
#ifndef AMTCAL_BUS_SEQPACKET_CAN_CHANNEL_HPP
#define AMTCAL_BUS_SEQPACKET_CAN_CHANNEL_HPP

#include <memory>
#include <utility>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/unique_fd.hpp"

namespace amtcal::bus {

class SeqpacketCanChannel final : public CanChannel {
 public:
  struct Pair {
    std::unique_ptr<SeqpacketCanChannel> a, b;  ///< null unless status.ok()
    CanStatus status;
  };
  /// Both ends CAN FD capable when fd_enabled.
  static Pair make_pair(bool fd_enabled);

  CanStatus write(const CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  CanStatus read(CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  bool fd_enabled() const override { return fd_enabled_; }
  /// The descriptor (tests inject raw datagrams through the peer's).
  int native_handle() const { return fd_.get(); }

 private:
  SeqpacketCanChannel(UniqueFd fd, bool fd_enabled) : fd_(std::move(fd)), fd_enabled_(fd_enabled) {}
  UniqueFd fd_;
  bool fd_enabled_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_SEQPACKET_CAN_CHANNEL_HPP
