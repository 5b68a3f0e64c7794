#include "amtcal/bus/tcu_node.hpp"

namespace amtcal::bus {

tcu::CanTxSignals can_tx_signals(const tcu::TcuOutputs& o) {
  tcu::CanTxSignals s{};
  s.current_gear = o.current_gear;
  s.target_gear = o.target_gear;
  s.shift_state = o.shift_state;
  s.torque_request_Nm = o.engine_torque_request_Nm;
  s.torque_intervention_active = o.torque_intervention_active;
  s.active_dtc_count = o.active_dtc_count;
  // TcuOutputs does not carry the fault-reaction level or the lamp request yet (issue 5
  // adds them, and frames built inside tcu_step); until then both go out as "none".
  s.fault_reaction = 0U;
  s.warning_lamp = false;
  return s;
}

TcuNode::TcuNode() : calibration_(tcu::default_calibration()), outputs_(tcu::safe_outputs()) {
  tcu::tcu_init(state_);
  tcu::can_rx_init(rx_);
  tcu::can_tx_init(tx_);
  inputs_.driver = tcu::DriverInputs{tcu::SelectorLever::Neutral, tcu::DrivingMode::Middle, false, false};
}

void TcuNode::step(CanChannel& channel) {
  tcu::CanFrame rx_frames[tcu::kCanRxMaxFramesPerStep];
  const uint32_t n = receive_tcu_frames(channel, rx_frames, tcu::kCanRxMaxFramesPerStep, counters_.rx);
  tcu::can_rx_step(rx_, rx_frames, n);
  inputs_.can = rx_.can;
  // Without a valid SCU_Driver message the lever is taken as Neutral (no drive request).
  inputs_.driver = rx_.driver_message_valid
                       ? rx_.driver
                       : tcu::DriverInputs{tcu::SelectorLever::Neutral, tcu::DrivingMode::Middle, false, false};
  outputs_ = tcu::tcu_step(state_, calibration_, inputs_);

  tcu::CanFrame tx_frames[tcu::kCanTxMessageCount];
  const uint32_t m = tcu::can_tx_step(tx_, can_tx_signals(outputs_), tx_frames);
  for (uint32_t i = 0; i < m; ++i) {
    const CanStatus s = channel.write(from_tcu(tx_frames[i]), std::chrono::milliseconds(0));
    if (s.ok()) {
      ++counters_.frames_out;
    } else {
      ++counters_.tx_failures;
      counters_.last_tx_error = s;
    }
  }
}

}  // namespace amtcal::bus
