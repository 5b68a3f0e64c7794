#include "amtcal/bus/tcu_node.hpp"

#include <algorithm>

namespace amtcal::bus {
namespace {

/// Frames drained per step: the TCU's own capacity plus the bench I/O's sensor frames.
constexpr uint32_t kNodeRxCapacity = tcu::kCanRxMaxFramesPerStep + 2U * kBenchIoSensorMessageCount;

}  // namespace

TcuNode::TcuNode(TcuNodeOptions options)
    : options_(options), calibration_(tcu::default_calibration()), outputs_(tcu::safe_outputs()) {
  tcu::tcu_init(state_);
  inputs_.driver = options_.hardwired_driver;
  running_ = !options_.bench_io;
}

void TcuNode::take_sensor_frames(const tcu::CanFrame* frames, uint32_t count) {
  bench_rx_.step(frames, count);
  for (uint32_t i = 0; i < kBenchIoSensorMessageCount; ++i) {
    const auto m = static_cast<BenchIoMessage>(i);
    if (bench_rx_.accepted_this_step(m)) {
      decode_sensor_frame(m, bench_rx_.last_accepted(m), inputs_.sensors);
    } else if (!bench_rx_.fresh(m)) {
      invalidate_sensor_message(m, inputs_.sensors);
    }  // else: the last accepted values are held until the message's timeout
  }
  running_ = running_ || bench_rx_.all_seen();
}

void TcuNode::step(CanChannel& channel, bool previous_step_overran) {
  // Everything the channel holds is drained (and counted). Bench-I/O frames go to the sensor
  // side; the TCU takes the others up to its per-step capacity, in arrival order, and the
  // rest counts as overflow.
  tcu::CanFrame received[kNodeRxCapacity];
  tcu::CanFrame bench[kNodeRxCapacity];
  const uint32_t n = receive_tcu_frames(channel, received, kNodeRxCapacity, counters_.rx);
  uint32_t k = 0, b = 0;
  for (uint32_t i = 0; i < n; ++i) {
    if (options_.bench_io && bench_rx_.receives(received[i].id)) {
      bench[b++] = received[i];
    } else if (k < tcu::kTcuMaxRxFramesPerStep) {
      inputs_.rx_frames[k++] = received[i];
    } else {
      ++counters_.rx.overflow_frames;
    }
  }
  inputs_.rx_frame_count = k;
  if (options_.bench_io) take_sensor_frames(bench, b);
  if (!running_) {  // bench I/O: no sensors yet, the TCU does not start
    ++counters_.waiting_steps;
    return;
  }
  inputs_.step_overrun = previous_step_overran;
  outputs_ = tcu::tcu_step(state_, calibration_, inputs_);

  const uint32_t m = std::min(outputs_.tx_frame_count, tcu::kTcuMaxTxFramesPerStep);
  for (uint32_t i = 0; i < m; ++i) send_counted(channel, outputs_.tx_frames[i], counters_.tx);
  if (options_.bench_io) {
    for (const tcu::CanFrame& f : bench_tx_.actuator_frames(outputs_)) send_counted(channel, f, counters_.tx);
  }
}

TcuNodeCounters TcuNode::counters() const {
  TcuNodeCounters c = counters_;
  c.bench_rx = bench_rx_.counters();
  return c;
}

const tcu::CanRxState& TcuNode::can_rx() const { return state_.shift_management.rx; }

}  // namespace amtcal::bus
