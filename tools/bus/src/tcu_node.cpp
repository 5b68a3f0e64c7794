#include "amtcal/bus/tcu_node.hpp"

#include <algorithm>

namespace amtcal::bus {
namespace {

/// The hard-wired lever and mode switch of the node: none is wired, so Neutral/Middle. A
/// valid SCU_Driver message takes precedence inside the TCU (tcu_io.hpp).
constexpr tcu::DriverInputs kNeutralDriver{tcu::SelectorLever::Neutral, tcu::DrivingMode::Middle, false, false};

}  // namespace

TcuNode::TcuNode() : calibration_(tcu::default_calibration()), outputs_(tcu::safe_outputs()) {
  tcu::tcu_init(state_);
  inputs_.driver = kNeutralDriver;
}

void TcuNode::step(CanChannel& channel, bool previous_step_overran) {
  // Everything the channel holds is drained (and counted); the TCU takes its per-step
  // capacity, in arrival order, and the rest counts as overflow.
  tcu::CanFrame rx_frames[tcu::kCanRxMaxFramesPerStep];
  const uint32_t n = receive_tcu_frames(channel, rx_frames, tcu::kCanRxMaxFramesPerStep, counters_.rx);
  const uint32_t k = std::min(n, tcu::kTcuMaxRxFramesPerStep);
  std::copy_n(rx_frames, k, inputs_.rx_frames);
  inputs_.rx_frame_count = k;
  counters_.rx.overflow_frames += n - k;
  inputs_.step_overrun = previous_step_overran;
  outputs_ = tcu::tcu_step(state_, calibration_, inputs_);

  const uint32_t m = std::min(outputs_.tx_frame_count, tcu::kTcuMaxTxFramesPerStep);
  for (uint32_t i = 0; i < m; ++i) {
    const CanStatus s = channel.write(from_tcu(outputs_.tx_frames[i]), std::chrono::milliseconds(0));
    if (s.ok()) {
      ++counters_.frames_out;
    } else {
      ++counters_.tx_failures;
      counters_.last_tx_error = s;
    }
  }
}

const tcu::CanRxState& TcuNode::can_rx() const { return state_.shift_management.rx; }

}  // namespace amtcal::bus
