#include "amtcal/bus/memory_can_channel.hpp"

#include <string>

namespace amtcal::bus {

MemoryCanChannel::Pair MemoryCanChannel::make_pair(std::size_t capacity_frames, bool fd_enabled) {
  auto a_to_b = std::make_shared<Queue>();
  auto b_to_a = std::make_shared<Queue>();
  a_to_b->capacity = capacity_frames;
  b_to_a->capacity = capacity_frames;
  Pair p;
  p.a.reset(new MemoryCanChannel(b_to_a, a_to_b, fd_enabled));
  p.b.reset(new MemoryCanChannel(a_to_b, b_to_a, fd_enabled));
  return p;
}

CanStatus MemoryCanChannel::write(const CanWireFrame& frame, std::chrono::milliseconds timeout) {
  if (frame.fd && !fd_enabled_) return {CanErrorCode::FdNotSupported, "write memory: CAN FD is not enabled"};
  // The same length rules as the wire (to_linux checks them).
  if (frame.fd) {
    struct canfd_frame f;
    CanStatus s = to_linux(frame, f);
    if (!s.ok()) return s;
  } else {
    struct can_frame f;
    CanStatus s = to_linux(frame, f);
    if (!s.ok()) return s;
  }
  std::unique_lock<std::mutex> lock(tx_->mutex);
  const auto has_room = [&] { return tx_->frames.size() < tx_->capacity; };
  // A zero timeout only looks: a timed wait would cost a futex call per poll.
  const bool ready = timeout.count() <= 0 ? has_room() : tx_->changed.wait_for(lock, timeout, has_room);
  if (!ready) {
    return {CanErrorCode::Timeout, "write memory: queue full for " + std::to_string(timeout.count()) + " ms"};
  }
  tx_->frames.push_back(frame);
  tx_->changed.notify_all();
  return CanStatus::success();
}

CanStatus MemoryCanChannel::read(CanWireFrame& frame, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(rx_->mutex);
  const auto has_frame = [&] { return !rx_->frames.empty(); };
  const bool ready = timeout.count() <= 0 ? has_frame() : rx_->changed.wait_for(lock, timeout, has_frame);
  if (!ready) {
    return {CanErrorCode::Timeout, "read memory: timed out after " + std::to_string(timeout.count()) + " ms"};
  }
  frame = rx_->frames.front();
  rx_->frames.pop_front();
  rx_->changed.notify_all();
  return CanStatus::success();
}

}  // namespace amtcal::bus
