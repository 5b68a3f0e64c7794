// The node side of the TCU's bus: drains a CAN channel without waiting, hands every frame
// the TCU can take (classic 11-bit data frames) to the caller's buffer, and counts what it
// ignores. Identifier, DLC and E2E checks are the TCU's can_rx's (it counts unknown IDs,
// wrong DLCs and bad checksums); this layer only counts what can_rx never sees.
#ifndef AMTCAL_BUS_TCU_FRAME_RECEIVER_HPP
#define AMTCAL_BUS_TCU_FRAME_RECEIVER_HPP

#include <cstdint>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/tcu/can_frame.hpp"

namespace amtcal::bus {

struct CanReceiveCounters {
  uint64_t frames_in = 0;      ///< handed to the TCU
  uint64_t bad_datagrams = 0;  ///< BadFrame from the channel (wrong size, length)
  uint64_t not_for_tcu = 0;    ///< FD, extended, remote or over-length frames
  uint64_t error_frames = 0;   ///< controller error frames other than bus-off
  uint64_t bus_off_events = 0;
  uint64_t overflow_frames = 0;  ///< read beyond the buffer's capacity in one call (dropped)
  uint64_t channel_errors = 0;   ///< other failures (closed, system)
  CanStatus last_error;          ///< the most recent non-timeout failure
};

/// Reads until the channel has nothing more (at most 4 x capacity reads, so a flooding
/// peer cannot stall the step); returns the number of frames written to out[0..].
uint32_t receive_tcu_frames(CanChannel& channel, tcu::CanFrame* out, uint32_t capacity, CanReceiveCounters& counters);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_TCU_FRAME_RECEIVER_HPP
