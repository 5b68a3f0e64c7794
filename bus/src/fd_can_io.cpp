#include "amtcal/bus/fd_can_io.hpp"

#include <linux/can/error.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace amtcal::bus {
namespace {

/// Waits for `events` on fd; Timeout when the time passes, the errno status on failure.
/// EINTR restarts the wait with the full timeout (bounded by the caller's own loop).
CanStatus wait_for(int fd, short events, const std::string& what, std::chrono::milliseconds timeout) {
  struct pollfd p {
    fd, events, 0
  };
  int n = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    n = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (n >= 0 || errno != EINTR) break;
  }
  if (n < 0) return can_status_from_errno(what, errno);
  if (n == 0) return {CanErrorCode::Timeout, what + ": timed out after " + std::to_string(timeout.count()) + " ms"};
  if ((p.revents & POLLNVAL) != 0) return {CanErrorCode::System, what + ": invalid descriptor"};
  if ((p.revents & (POLLHUP | POLLERR)) != 0 && (p.revents & events) == 0) {
    return {CanErrorCode::Closed, what + ": peer closed the channel"};
  }
  return CanStatus::success();
}

}  // namespace

CanStatus fd_write_frame(int fd, const std::string& name, bool fd_enabled, const CanWireFrame& frame,
                         std::chrono::milliseconds timeout) {
  const std::string what = "write " + name;
  if (frame.fd && !fd_enabled) return {CanErrorCode::FdNotSupported, what + ": CAN FD is not enabled"};
  std::array<uint8_t, CANFD_MTU> bytes{};
  std::size_t size = 0;
  if (frame.fd) {
    struct canfd_frame f;
    CanStatus s = to_linux(frame, f);
    if (!s.ok()) return s;
    std::memcpy(bytes.data(), &f, sizeof f);
    size = CANFD_MTU;
  } else {
    struct can_frame f;
    CanStatus s = to_linux(frame, f);
    if (!s.ok()) return s;
    std::memcpy(bytes.data(), &f, sizeof f);
    size = CAN_MTU;
  }
  CanStatus ready = wait_for(fd, POLLOUT, what, timeout);
  if (!ready.ok()) return ready;
  // MSG_NOSIGNAL: a closed socketpair peer is an error value, not SIGPIPE.
  const ssize_t n = ::send(fd, bytes.data(), size, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n < 0) return can_status_from_errno(what, errno);
  if (static_cast<std::size_t>(n) != size) return {CanErrorCode::System, what + ": short write"};
  return CanStatus::success();
}

CanStatus fd_read_frame(int fd, const std::string& name, CanWireFrame& frame, std::chrono::milliseconds timeout) {
  const std::string what = "read " + name;
  CanStatus ready = wait_for(fd, POLLIN, what, timeout);
  if (!ready.ok()) return ready;
  // One byte more than the largest frame: MSG_TRUNC reports the real size of a longer one.
  std::array<uint8_t, CANFD_MTU + 1> bytes{};
  const ssize_t n = ::recv(fd, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) return can_status_from_errno(what, errno);
  if (n == 0) return {CanErrorCode::Closed, what + ": peer closed the channel"};
  CanStatus parsed = from_linux_datagram(bytes.data(), static_cast<std::size_t>(n), frame);
  if (!parsed.ok()) return {parsed.code, what + ": " + parsed.message};
  if ((frame.can_id & CAN_ERR_FLAG) != 0U) {
    if ((frame.can_id & CAN_ERR_BUSOFF) != 0U) return {CanErrorCode::BusOff, what + ": controller is bus-off"};
    char error_class[16];
    std::snprintf(error_class, sizeof error_class, "0x%x", frame.can_id & CAN_ERR_MASK);
    return {CanErrorCode::ControllerError, what + ": error frame, class " + error_class + " (linux/can/error.h)"};
  }
  return CanStatus::success();
}

}  // namespace amtcal::bus
