// The TCU as a bus node: each 1 ms step hands the frames received since the last step to
// tcu_step (which unpacks and checks them itself: DBC codec, E2E, timeouts) and sends the
// frames it produced (TCU_Status 10 ms, TCU_Diag 100 ms). The node only moves frames and
// passes the scheduler's deadline-miss flag as TcuInputs::step_overrun.
//
// With bench I/O (TcuNodeOptions::bench_io, for a run against amtcal-plant-node) the node also
// takes the TCU's hard-wired sensors from the bench-I/O frames (amtcal_bench_io.dbc) and sends
// the power-stage outputs as actuator frames; it waits (no tcu_step) until every sensor frame
// has arrived once, and a sensor frame older than its timeout reaches the TCU as NaN (no
// signal: the TCU's input conditioning and monitors handle it). Without bench I/O the sensors
// stay at zero (a run against the remote ECU simulator only).
#ifndef AMTCAL_BUS_TCU_NODE_HPP
#define AMTCAL_BUS_TCU_NODE_HPP

#include <cstdint>

#include "amtcal/bus/bench_io_codec.hpp"
#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/can_transmit.hpp"
#include "amtcal/bus/tcu_frame_receiver.hpp"
#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal::bus {

struct TcuNodeOptions {
  bool bench_io = false;
  /// The hard-wired lever and mode switch (a valid SCU_Driver message takes precedence).
  tcu::DriverInputs hardwired_driver{tcu::SelectorLever::Neutral, tcu::DrivingMode::Middle, false, false};
};

struct TcuNodeCounters {
  CanReceiveCounters rx;
  BenchIoRxCounters bench_rx;
  uint64_t waiting_steps = 0;  ///< bench I/O: steps before the first complete set of sensor frames
  CanTransmitCounters tx;
};

class TcuNode {
 public:
  explicit TcuNode(TcuNodeOptions options = {});

  /// One 1 ms step over the channel; never throws, never blocks. previous_step_overran:
  /// the scheduler's deadline-miss flag (TcuInputs::step_overrun where the TCU takes it).
  void step(CanChannel& channel, bool previous_step_overran = false);

  const tcu::TcuState& state() const { return state_; }
  const tcu::TcuOutputs& outputs() const { return outputs_; }
  /// The TCU's CAN reception state (counters, decoded signals): TcuState's.
  const tcu::CanRxState& can_rx() const;
  TcuNodeCounters counters() const;
  /// The sensors handed to the last tcu_step (bench I/O: decoded from the frames).
  const tcu::SensorInputs& sensors() const { return inputs_.sensors; }
  /// Bench I/O: false while the node still waits for the plant's first sensor frames.
  bool running() const { return running_; }

 private:
  void take_sensor_frames(const tcu::CanFrame* frames, uint32_t count);

  TcuNodeOptions options_;
  tcu::TcuCalibration calibration_;
  tcu::TcuState state_{};
  tcu::TcuOutputs outputs_;
  tcu::TcuInputs inputs_{};
  TcuNodeCounters counters_;
  BenchIoReceiver bench_rx_{BenchIoReceiver::Side::Tcu};
  BenchIoSender bench_tx_;
  bool running_ = false;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_TCU_NODE_HPP
