// A raw SocketCAN socket bound to one interface (vcan0, can0), classic CAN with optional
// CAN FD. Opening checks that the interface exists and is up and subscribes to bus-off and
// controller error frames, so read() reports them.
#ifndef AMTCAL_BUS_SOCKETCAN_CHANNEL_HPP
#define AMTCAL_BUS_SOCKETCAN_CHANNEL_HPP

#include <memory>
#include <string>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/unique_fd.hpp"

namespace amtcal::bus {

class SocketCanChannel final : public CanChannel {
 public:
  struct OpenResult {
    std::unique_ptr<SocketCanChannel> channel;  ///< null unless status.ok()
    CanStatus status;
  };

  /// NoCanSupport (kernel without CAN), NoSuchInterface, InterfaceDown, FdNotSupported
  /// (enable_fd on an interface whose MTU is not CANFD_MTU) or System.
  static OpenResult open(const std::string& interface_name, bool enable_fd);

  CanStatus write(const CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  CanStatus read(CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  bool fd_enabled() const override { return fd_enabled_; }
  const std::string& interface_name() const { return name_; }

 private:
  SocketCanChannel(UniqueFd fd, std::string name, bool fd_enabled)
      : fd_(std::move(fd)), name_(std::move(name)), fd_enabled_(fd_enabled) {}
  UniqueFd fd_;
  std::string name_;
  bool fd_enabled_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_SOCKETCAN_CHANNEL_HPP
