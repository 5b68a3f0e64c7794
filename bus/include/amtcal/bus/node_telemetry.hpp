// What each bus participant publishes on LCM (docs/BUSES.md). Each message type comes from the
// side that owns its data, so a log of a two-node run holds every type once:
//   TCU node:   tcu_state (every N ms) and shift_event (each state-machine transition, exact);
//   plant node: plant_state (every N ms) and shift_quality (once per completed shift,
//               evaluated on the plant truth; the shift state comes from TCU_Status);
//   amtcal-sil: all four for each synchronizer shift it runs.
#ifndef AMTCAL_BUS_NODE_TELEMETRY_HPP
#define AMTCAL_BUS_NODE_TELEMETRY_HPP

#include <cstdint>
#include <optional>

#include "amtcal/bus/lcm_publisher.hpp"
#include "amtcal/bus/shift_telemetry.hpp"
#include "amtcal/calib/sil/sil_trace_recorder.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal::bus {

class TcuNodeTelemetry {
 public:
  TcuNodeTelemetry(LcmPublisher& publisher, uint32_t tcu_state_every_ms);
  /// After each TCU step (step k, time_s = its time).
  void step(uint64_t k, double time_s, const tcu::TcuOutputs& outputs, const tcu::TcuState& state);
  uint64_t events() const { return events_; }

 private:
  LcmPublisher& publisher_;
  uint32_t every_ms_;
  ShiftEventDetector events_detector_;
  uint64_t events_ = 0;
};

class PlantNodeTelemetry {
 public:
  PlantNodeTelemetry(LcmPublisher& publisher, uint32_t plant_state_every_ms);
  /// Each plant cycle k with the plant truth and the TCU's status as last received.
  /// Returns the criteria it published, if a shift completed in this cycle.
  std::optional<calib::ShiftCriteria> step(uint64_t k, const plant::PlantOutputs& truth, const ShiftStatus& tcu_status);
  const ShiftQualityMonitor& monitor() const { return monitor_; }

 private:
  LcmPublisher& publisher_;
  uint32_t every_ms_;
  ShiftEventDetector detector_;
  ShiftQualityMonitor monitor_;
};

/// amtcal-sil: one synchronizer shift from its trace recorder (the trace's columns in
/// plant_state / tcu_state, one message each per row; the other fields stay 0), the
/// evaluator's phase instants as shift_events (SYNC_STARTED at t_begin, SYNCHRONIZED at the
/// start of t3, then COMPLETED at t_end, or ABORTED when the shift failed) and the criteria as
/// shift_quality. from/to gear as the bench's.
void publish_sil_shift(LcmPublisher& publisher, const calib::TraceRecorder& recorder,
                       const calib::ShiftCriteria& criteria, int from_gear, int to_gear);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_NODE_TELEMETRY_HPP
