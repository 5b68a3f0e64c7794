// The TCU as a bus node: each 1 ms step takes the frames received since the last step
// through the TCU's CAN reception (DBC codec, E2E, timeouts), runs tcu_step, and sends
// the TCU's due frames (TCU_Status 10 ms, TCU_Diag 100 ms) from its CAN transmission.
// Where tcu_step does CAN itself (issue 5: TcuInputs::rx_frames, TcuOutputs::tx_frames) the
// node only moves frames; otherwise it runs can_rx / can_tx around tcu_step.
//
// Skeleton (issue 10): the hard-wired sensors of TcuInputs have no bus in the DBC yet, so
// they stay at their initial (zero) readings until the plant node defines sensor frames.
#ifndef AMTCAL_BUS_TCU_NODE_HPP
#define AMTCAL_BUS_TCU_NODE_HPP

#include <cstdint>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/tcu_frame_receiver.hpp"
#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/can_tx.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal::bus {

struct TcuNodeCounters {
  CanReceiveCounters rx;
  uint64_t frames_out = 0;
  uint64_t tx_failures = 0;  ///< write did not succeed (full, down, closed)
  CanStatus last_tx_error;
};

class TcuNode {
 public:
  TcuNode();

  /// One 1 ms step over the channel; never throws, never blocks. previous_step_overran:
  /// the scheduler's deadline-miss flag (TcuInputs::step_overrun where the TCU takes it).
  void step(CanChannel& channel, bool previous_step_overran = false);

  const tcu::TcuState& state() const { return state_; }
  const tcu::TcuOutputs& outputs() const { return outputs_; }
  /// The TCU's CAN reception state (counters, decoded signals).
  const tcu::CanRxState& can_rx() const;
  const TcuNodeCounters& counters() const { return counters_; }

 private:
  tcu::TcuCalibration calibration_;
  tcu::TcuState state_{};
  tcu::TcuOutputs outputs_;
  tcu::CanRxState rx_{};  ///< used where tcu_step does not receive CAN itself
  tcu::CanTxState tx_{};
  tcu::TcuInputs inputs_{};
  TcuNodeCounters counters_;
};

/// What TCU_Status / TCU_Diag carry, from the step's outputs.
tcu::CanTxSignals can_tx_signals(const tcu::TcuOutputs& outputs);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_TCU_NODE_HPP
