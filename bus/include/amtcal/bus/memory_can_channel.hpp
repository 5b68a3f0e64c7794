// Two connected in-memory CAN channels: what one end writes the other reads, in order,
// through a bounded queue per direction (a full queue behaves like a full transmit queue).
// Thread safe: the ends may live in different threads.
#ifndef AMTCAL_BUS_MEMORY_CAN_CHANNEL_HPP
#define AMTCAL_BUS_MEMORY_CAN_CHANNEL_HPP

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>

#include "amtcal/bus/can_channel.hpp"

namespace amtcal::bus {

class MemoryCanChannel final : public CanChannel {
 public:
  struct Pair {
    std::unique_ptr<MemoryCanChannel> a, b;
  };
  static Pair make_pair(std::size_t capacity_frames, bool fd_enabled);

  CanStatus write(const CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  CanStatus read(CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  bool fd_enabled() const override { return fd_enabled_; }

  struct Queue {
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<CanWireFrame> frames;
    std::size_t capacity = 0;
  };

 private:
  MemoryCanChannel(std::shared_ptr<Queue> rx, std::shared_ptr<Queue> tx, bool fd_enabled)
      : rx_(std::move(rx)), tx_(std::move(tx)), fd_enabled_(fd_enabled) {}
  std::shared_ptr<Queue> rx_, tx_;
  bool fd_enabled_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_MEMORY_CAN_CHANNEL_HPP
