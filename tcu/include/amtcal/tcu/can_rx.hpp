// CAN reception: per received message the E2E profile 1 check, the range check of every
// signal, deadline (timeout) monitoring, and the decoded values in CanInputs / DriverInputs.
// A frame is accepted only if its E2E status is usable (Initial, Ok, OkSomeLost) and every
// signal is in range; otherwise it is rejected, counted, and the message's valid flag is
// cleared while the values hold the last accepted ones. The E2E check runs once per frame
// and once per message cycle without a frame (NoNewData), as AUTOSAR's cyclic check does.
#ifndef AMTCAL_TCU_CAN_RX_HPP
#define AMTCAL_TCU_CAN_RX_HPP

#include <cstdint>

#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

/// Frames processed per 1 ms step at most (500 kbit/s carries about 4 frames per ms);
/// further frames in one step are dropped and counted.
constexpr uint32_t kCanRxMaxFramesPerStep = 16U;

struct CanRxMessageStatus {
  E2eP01ReceiverState e2e;
  uint16_t ms_since_frame;     ///< since any frame with this ID, saturating
  uint16_t ms_since_accepted;  ///< since the last accepted frame, saturating
  bool valid;                  ///< last frame accepted and no timeout
  bool timed_out;              ///< no accepted frame for rx_timeout_ms
  bool rejected_this_step;     ///< a frame failed E2E (CRC, sequence) or range this step
  bool accepted_this_step;
  uint32_t crc_errors;       ///< WrongCrc (includes wrong DLC, counter 15)
  uint32_t sequence_errors;  ///< WrongSequence
  uint32_t repeated_frames;  ///< Repeated
  uint32_t lost_frames;      ///< sum of frames reported lost by OkSomeLost
  uint32_t range_errors;     ///< E2E good but a signal outside its DBC range
  uint32_t timeouts;         ///< timeout onsets
};

struct CanRxState {
  CanRxMessageStatus message[kCanRxMessageCount];  ///< indexed like CanMessage
  CanInputs can;                                   ///< decoded vehicle signals
  DriverInputs driver;                             ///< decoded from SCU_Driver
  bool driver_message_valid;                       ///< SCU_Driver accepted and not timed out
  uint32_t unknown_frames;                         ///< IDs not received by the TCU
  uint32_t dropped_frames;                         ///< beyond kCanRxMaxFramesPerStep
};

/// All messages invalid, values zero, lever Neutral, mode Middle, timers at 0 (so each
/// message times out rx_timeout_ms after init unless a frame arrives).
void can_rx_init(CanRxState& state);

/// One 1 ms step with the frames received since the previous step (frames may be null
/// when frame_count is 0).
void can_rx_step(CanRxState& state, const CanFrame* frames, uint32_t frame_count);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CAN_RX_HPP
