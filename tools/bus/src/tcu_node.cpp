#include "amtcal/bus/tcu_node.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

namespace amtcal::bus {
namespace {

// Transitional: issue 5 moves CAN reception and transmission into tcu_step (TcuInputs gets
// rx_frames, TcuOutputs tx_frames, TcuState shift_management.rx). This node compiles
// against either TCU interface by detecting the member; once issue 5 is merged the
// "node runs can_rx/can_tx itself" branch can be deleted.
template <typename T, typename = void>
struct TcuOwnsCan : std::false_type {};
template <typename T>
struct TcuOwnsCan<T, std::void_t<decltype(std::declval<T&>().rx_frames)>> : std::true_type {};

constexpr tcu::DriverInputs kNeutralDriver{tcu::SelectorLever::Neutral, tcu::DrivingMode::Middle, false, false};

void send_frames(CanChannel& channel, const tcu::CanFrame* frames, uint32_t count, TcuNodeCounters& c) {
  for (uint32_t i = 0; i < count; ++i) {
    const CanStatus s = channel.write(from_tcu(frames[i]), std::chrono::milliseconds(0));
    if (s.ok()) {
      ++c.frames_out;
    } else {
      ++c.tx_failures;
      c.last_tx_error = s;
    }
  }
}

template <typename Inputs, typename Outputs, typename State>
void run_step(Inputs& in, Outputs& out, State& state, const tcu::TcuCalibration& calibration, tcu::CanRxState& own_rx,
              tcu::CanTxState& own_tx, CanChannel& channel, bool previous_overrun, TcuNodeCounters& c) {
  tcu::CanFrame rx_frames[tcu::kCanRxMaxFramesPerStep];
  const uint32_t n = receive_tcu_frames(channel, rx_frames, tcu::kCanRxMaxFramesPerStep, c.rx);
  if constexpr (TcuOwnsCan<Inputs>::value) {
    constexpr uint32_t kCapacity = static_cast<uint32_t>(std::extent<decltype(in.rx_frames)>::value);
    const uint32_t k = std::min(n, kCapacity);
    std::copy_n(rx_frames, k, in.rx_frames);
    in.rx_frame_count = k;
    c.rx.overflow_frames += n - k;
    in.step_overrun = previous_overrun;
    in.driver = kNeutralDriver;  // hard-wired fallback; SCU_Driver takes precedence inside the TCU
    out = tcu::tcu_step(state, calibration, in);
    constexpr uint32_t kTxCapacity = static_cast<uint32_t>(std::extent<decltype(out.tx_frames)>::value);
    send_frames(channel, out.tx_frames, std::min<uint32_t>(out.tx_frame_count, kTxCapacity), c);
    (void)own_rx;
    (void)own_tx;
  } else {
    (void)previous_overrun;  // this TCU interface has no overrun input
    tcu::can_rx_step(own_rx, rx_frames, n);
    in.can = own_rx.can;
    // Without a valid SCU_Driver message the lever is taken as Neutral (no drive request).
    in.driver = own_rx.driver_message_valid ? own_rx.driver : kNeutralDriver;
    out = tcu::tcu_step(state, calibration, in);
    tcu::CanFrame tx_frames[tcu::kCanTxMessageCount];
    const uint32_t m = tcu::can_tx_step(own_tx, can_tx_signals(out), tx_frames);
    send_frames(channel, tx_frames, m, c);
  }
}

template <typename State>
const tcu::CanRxState& rx_state(const State& state, const tcu::CanRxState& own_rx) {
  if constexpr (TcuOwnsCan<tcu::TcuInputs>::value) {
    (void)own_rx;
    return state.shift_management.rx;
  } else {
    (void)state;
    return own_rx;
  }
}

}  // namespace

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
  inputs_.driver = kNeutralDriver;
}

void TcuNode::step(CanChannel& channel, bool previous_step_overran) {
  run_step(inputs_, outputs_, state_, calibration_, rx_, tx_, channel, previous_step_overran, counters_);
}

const tcu::CanRxState& TcuNode::can_rx() const { return rx_state(state_, rx_); }

}  // namespace amtcal::bus
