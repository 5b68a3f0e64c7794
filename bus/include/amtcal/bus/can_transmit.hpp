// The nodes' one way of sending a frame: written without waiting (a node loop never blocks on
// a full queue; the frame is lost like on a bus-off controller) and counted as sent or failed.
#ifndef AMTCAL_BUS_CAN_TRANSMIT_HPP
#define AMTCAL_BUS_CAN_TRANSMIT_HPP

#include <chrono>
#include <cstdint>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/can_status.hpp"
#include "amtcal/bus/can_wire_frame.hpp"

namespace amtcal::bus {

struct CanTransmitCounters {
  uint64_t frames_out = 0;
  uint64_t tx_failures = 0;  ///< write did not succeed (full, down, closed)
  CanStatus last_tx_error;
};

inline void send_counted(CanChannel& channel, const tcu::CanFrame& f, CanTransmitCounters& counters) {
  const CanStatus s = channel.write(from_tcu(f), std::chrono::milliseconds(0));
  if (s.ok()) {
    ++counters.frames_out;
  } else {
    ++counters.tx_failures;
    counters.last_tx_error = s;
  }
}

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_CAN_TRANSMIT_HPP
