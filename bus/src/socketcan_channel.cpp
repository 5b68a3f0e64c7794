#include "amtcal/bus/socketcan_channel.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "amtcal/bus/fd_can_io.hpp"

namespace amtcal::bus {

SocketCanChannel::OpenResult SocketCanChannel::open(const std::string& name, bool enable_fd) {
  OpenResult r;
  if (name.empty() || name.size() >= IFNAMSIZ) {
    r.status = {CanErrorCode::NoSuchInterface, "'" + name + "' is not a valid interface name"};
    return r;
  }
  UniqueFd fd(::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW));
  if (!fd.valid()) {
    r.status = can_status_from_errno("socket(PF_CAN) for " + name, errno);
    return r;
  }
  struct ifreq ifr;
  std::memset(&ifr, 0, sizeof ifr);
  std::strncpy(ifr.ifr_name, name.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd.get(), SIOCGIFINDEX, &ifr) < 0) {
    r.status = can_status_from_errno(name, errno);
    return r;
  }
  const int index = ifr.ifr_ifindex;
  if (::ioctl(fd.get(), SIOCGIFFLAGS, &ifr) < 0) {
    r.status = can_status_from_errno("flags of " + name, errno);
    return r;
  }
  if ((ifr.ifr_flags & IFF_UP) == 0) {
    r.status = {CanErrorCode::InterfaceDown, name + ": interface is down (ip link set up " + name + ")"};
    return r;
  }
  if (enable_fd) {
    if (::ioctl(fd.get(), SIOCGIFMTU, &ifr) < 0) {
      r.status = can_status_from_errno("MTU of " + name, errno);
      return r;
    }
    if (ifr.ifr_mtu != CANFD_MTU) {
      r.status = {CanErrorCode::FdNotSupported,
                  name + ": MTU " + std::to_string(ifr.ifr_mtu) + " is not CAN FD's (ip link set " + name + " mtu 72)"};
      return r;
    }
    const int on = 1;
    if (::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      r.status = can_status_from_errno("CAN_RAW_FD_FRAMES on " + name, errno);
      return r;
    }
  }
  // Error frames the node must see: bus-off, controller problems, restarts.
  const can_err_mask_t errors = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_RESTARTED;
  if (::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) < 0) {
    r.status = can_status_from_errno("CAN_RAW_ERR_FILTER on " + name, errno);
    return r;
  }
  struct sockaddr_can addr;
  std::memset(&addr, 0, sizeof addr);
  addr.can_family = AF_CAN;
  addr.can_ifindex = index;
  if (::bind(fd.get(), reinterpret_cast<struct sockaddr*>(&addr), sizeof addr) < 0) {
    r.status = can_status_from_errno("bind " + name, errno);
    return r;
  }
  r.channel.reset(new SocketCanChannel(std::move(fd), name, enable_fd));
  return r;
}

CanStatus SocketCanChannel::write(const CanWireFrame& frame, std::chrono::milliseconds timeout) {
  return fd_write_frame(fd_.get(), name_, fd_enabled_, frame, timeout);
}

CanStatus SocketCanChannel::read(CanWireFrame& frame, std::chrono::milliseconds timeout) {
  return fd_read_frame(fd_.get(), name_, frame, timeout);
}

}  // namespace amtcal::bus
