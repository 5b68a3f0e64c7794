// The TCU as a bus node: each 1 ms step hands the frames received since the last step to
// tcu_step (which unpacks and checks them itself: DBC codec, E2E, timeouts) and sends the
// frames it produced (TCU_Status 10 ms, TCU_Diag 100 ms). The node only moves frames and
// passes the scheduler's deadline-miss flag as TcuInputs::step_overrun.
//
// Skeleton (issue 10): the hard-wired sensors of TcuInputs have no bus in the DBC yet, so
// they stay at their initial (zero) readings until the plant node defines sensor frames.
#ifndef AMTCAL_BUS_TCU_NODE_HPP
#define AMTCAL_BUS_TCU_NODE_HPP

#include <cstdint>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/tcu_frame_receiver.hpp"
#include "amtcal/tcu/can_rx.hpp"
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
  /// The TCU's CAN reception state (counters, decoded signals): TcuState's.
  const tcu::CanRxState& can_rx() const;
  const TcuNodeCounters& counters() const { return counters_; }

 private:
  tcu::TcuCalibration calibration_;
  tcu::TcuState state_{};
  tcu::TcuOutputs outputs_;
  tcu::TcuInputs inputs_{};
  TcuNodeCounters counters_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_TCU_NODE_HPP
