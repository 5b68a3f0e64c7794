// Packing and reception of the bench-I/O frames (bench_io_messages.hpp, amtcal_bench_io.dbc):
// the TCU's hard-wired SensorInputs as four sensor frames, the power-stage part of TcuOutputs
// (duties, switch valves, torque intervention) as two actuator frames, both through the TCU's
// own DBC codec and E2E profile 1. The receiver judges every frame (DLC, CRC, counter) and
// its message's timeout, counts what it rejects, and keeps the last accepted frame.
#ifndef AMTCAL_BUS_BENCH_IO_CODEC_HPP
#define AMTCAL_BUS_BENCH_IO_CODEC_HPP

#include <array>
#include <cstdint>

#include "amtcal/bus/bench_io_messages.hpp"
#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal::bus {

constexpr uint32_t kBenchIoActuatorMessageCount = kBenchIoMessageCount - kBenchIoSensorMessageCount;

/// One E2E alive counter per message.
class BenchIoSender {
 public:
  BenchIoSender();
  /// The four sensor frames of one reading (Positions, Speeds, Supply, Currents).
  std::array<tcu::CanFrame, kBenchIoSensorMessageCount> sensor_frames(const tcu::SensorInputs& s);
  /// The two actuator frames of one TCU step (Valves, Engine).
  std::array<tcu::CanFrame, kBenchIoActuatorMessageCount> actuator_frames(const tcu::TcuOutputs& out);

 private:
  tcu::CanFrame protect(BenchIoMessage m, tcu::CanFrame f);
  std::array<tcu::E2eP01SenderState, kBenchIoMessageCount> e2e_{};
};

/// The signals of one accepted sensor frame into `s` (the frame's fields only).
void decode_sensor_frame(BenchIoMessage m, const tcu::CanFrame& f, tcu::SensorInputs& s);
/// The fields of one sensor message set to NaN: "no signal" for the TCU's input conditioning.
void invalidate_sensor_message(BenchIoMessage m, tcu::SensorInputs& s);
/// The signals of one accepted actuator frame into `out` (duties, SV1/SV2, torque request).
void decode_actuator_frame(BenchIoMessage m, const tcu::CanFrame& f, tcu::TcuOutputs& out);

struct BenchIoRxCounters {
  uint64_t accepted = 0;
  uint64_t wrong_dlc = 0;
  uint64_t crc_errors = 0;       ///< E2E WrongCrc (also counter value 15)
  uint64_t sequence_errors = 0;  ///< E2E WrongSequence
  uint64_t repeated = 0;         ///< E2E Repeated (stale data)
  uint64_t timeouts = 0;         ///< a message went rx_timeout_ms without an accepted frame
};

/// Reception of one side's messages: the TCU side takes the sensor frames, the plant side
/// the actuator frames. One step() per 1 ms cycle, with that cycle's frames of those messages.
class BenchIoReceiver {
 public:
  enum class Side { Tcu, Plant };
  explicit BenchIoReceiver(Side side);

  /// True for an identifier this side receives.
  bool receives(uint32_t can_id) const;
  /// Judges the frames (any order, other identifiers ignored) and advances the timeouts.
  void step(const tcu::CanFrame* frames, uint32_t count);
  /// An accepted frame of m arrived less than its rx_timeout_ms ago.
  bool fresh(BenchIoMessage m) const;
  /// An accepted frame of m arrived in the last step().
  bool accepted_this_step(BenchIoMessage m) const;
  /// Every message of this side has been accepted at least once.
  bool all_seen() const;
  const tcu::CanFrame& last_accepted(BenchIoMessage m) const;
  const BenchIoRxCounters& counters() const { return counters_; }

 private:
  uint32_t first_, end_;
  std::array<tcu::E2eP01ReceiverState, kBenchIoMessageCount> e2e_{};
  std::array<uint32_t, kBenchIoMessageCount> ms_since_accepted_{};
  std::array<bool, kBenchIoMessageCount> seen_{}, accepted_now_{};
  std::array<tcu::CanFrame, kBenchIoMessageCount> last_{};
  BenchIoRxCounters counters_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_BENCH_IO_CODEC_HPP
