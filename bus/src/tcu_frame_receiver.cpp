#include "amtcal/bus/tcu_frame_receiver.hpp"

namespace amtcal::bus {

uint32_t receive_tcu_frames(CanChannel& channel, tcu::CanFrame* out, uint32_t capacity, CanReceiveCounters& counters) {
  uint32_t n = 0;
  const uint32_t max_reads = 4U * (capacity + 1U);
  for (uint32_t i = 0; i < max_reads; ++i) {
    CanWireFrame wire;
    const CanStatus s = channel.read(wire, std::chrono::milliseconds(0));
    if (s.code == CanErrorCode::Timeout) break;  // drained
    if (!s.ok()) {
      switch (s.code) {
        case CanErrorCode::BadFrame:
          ++counters.bad_datagrams;
          break;
        case CanErrorCode::BusOff:
          ++counters.bus_off_events;
          break;
        case CanErrorCode::ControllerError:
          ++counters.error_frames;
          break;
        default:
          ++counters.channel_errors;
          break;
      }
      counters.last_error = s;
      if (s.code == CanErrorCode::Closed || s.code == CanErrorCode::System) break;  // nothing more will come
      continue;
    }
    tcu::CanFrame f{};
    if (to_tcu(wire, f) != TcuFrameReject::None) {
      ++counters.not_for_tcu;
      continue;
    }
    if (n >= capacity) {
      ++counters.overflow_frames;
      continue;
    }
    out[n] = f;
    ++n;
    ++counters.frames_in;
  }
  return n;
}

}  // namespace amtcal::bus
