// Shift telemetry for the LCM bus, shared by amtcal-sil and both nodes: a shift_event at each
// transition of the TCU's gear-shift state machine, and once per completed shift the
// shift_quality of that shift, computed by the evaluator (calib::evaluate_shift) on the trace
// recorded from the shift's request to its completion.
#ifndef AMTCAL_BUS_SHIFT_TELEMETRY_HPP
#define AMTCAL_BUS_SHIFT_TELEMETRY_HPP

#include <cstdint>
#include <optional>

#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/calib/quality/shift_trace.hpp"
#include "amtcal/plant/plant_io.hpp"
#include "amtcal_lcm/shift_event.hpp"

namespace amtcal::bus {

/// What the state machine reports in one step (TcuOutputs, or TCU_Status on the bus).
struct ShiftStatus {
  uint8_t shift_state = 0;   ///< tcu::ShiftState id
  uint8_t current_gear = 0;  ///< tcu::Gear
  uint8_t target_gear = 0;
  uint8_t shift_kind = 0;  ///< tcu::ShiftKind (0 when not known, e.g. from TCU_Status)
};

class ShiftEventDetector {
 public:
  /// The event of this step's transition, if the state changed (the state before the first
  /// step is Idle).
  std::optional<amtcal_lcm::shift_event> step(double time_s, const ShiftStatus& status);

 private:
  uint8_t last_state_ = 0;
  int8_t from_gear_ = 0;
};

/// Records the evaluator's trace columns from the plant truth while a shift runs and evaluates
/// it when the shift completes (a COMPLETED event). Aborted shifts are not evaluated. The
/// evaluator's positions are the shift's own (calib::shift_evaluation_settings of the
/// REQUESTED event's from/to gear) unless fixed settings are given.
class ShiftQualityMonitor {
 public:
  ShiftQualityMonitor() = default;
  explicit ShiftQualityMonitor(calib::EvaluationSettings fixed_settings);
  /// One sample at time_s; event: this step's (from ShiftEventDetector). Returns the criteria
  /// when the event completes a shift.
  std::optional<calib::ShiftCriteria> step(double time_s, const plant::PlantOutputs& truth, bool sync_request,
                                           const std::optional<amtcal_lcm::shift_event>& event);
  /// The trace the last criteria were computed on.
  const calib::ShiftTrace& last_trace() const { return last_; }

 private:
  std::optional<calib::EvaluationSettings> fixed_;
  calib::EvaluationSettings settings_;
  bool recording_ = false;
  calib::ShiftTrace trace_, last_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_SHIFT_TELEMETRY_HPP
