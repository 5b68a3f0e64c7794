#include "amtcal/bus/shift_telemetry.hpp"

#include <stdexcept>

#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"

namespace amtcal::bus {
namespace {

constexpr auto kIdle = static_cast<uint8_t>(tcu::ShiftState::Idle);
constexpr auto kSynchronize = static_cast<uint8_t>(tcu::ShiftState::Synchronize);
constexpr auto kFailsafe = static_cast<uint8_t>(tcu::ShiftState::Failsafe);

int8_t event_of(uint8_t from, uint8_t to) {
  using E = amtcal_lcm::shift_event;
  if (to == kFailsafe) return E::ABORTED;
  if (from == kIdle) return E::REQUESTED;
  if (to == kIdle) return from == kFailsafe ? E::STATE_CHANGED : E::COMPLETED;
  if (to == kSynchronize) return E::SYNC_STARTED;
  if (from == kSynchronize) return E::SYNCHRONIZED;
  return E::STATE_CHANGED;
}

void clear(calib::ShiftTrace& t) { t = calib::ShiftTrace{}; }

}  // namespace

std::optional<amtcal_lcm::shift_event> ShiftEventDetector::step(double time_s, const ShiftStatus& s) {
  if (s.shift_state == last_state_) return std::nullopt;
  amtcal_lcm::shift_event e{};
  e.utime = 0;
  e.time_s = time_s;
  e.event = event_of(last_state_, s.shift_state);
  if (e.event == amtcal_lcm::shift_event::REQUESTED) from_gear_ = static_cast<int8_t>(s.current_gear);
  e.from_gear = from_gear_;
  e.to_gear = static_cast<int8_t>(s.target_gear);
  e.shift_kind = static_cast<int8_t>(s.shift_kind);
  e.shift_state = s.shift_state;
  last_state_ = s.shift_state;
  return e;
}

ShiftQualityMonitor::ShiftQualityMonitor(calib::EvaluationSettings fixed_settings)
    : fixed_(std::move(fixed_settings)) {}

std::optional<calib::ShiftCriteria> ShiftQualityMonitor::step(double time_s, const plant::PlantOutputs& o,
                                                              bool sync_request,
                                                              const std::optional<amtcal_lcm::shift_event>& event) {
  using E = amtcal_lcm::shift_event;
  if (event && event->event == E::REQUESTED) {
    clear(trace_);
    recording_ = true;
    settings_ = fixed_ ? *fixed_ : calib::shift_evaluation_settings(event->from_gear, event->to_gear);
  }
  if (!recording_) return std::nullopt;
  // The evaluator's columns as the SiL trace recorder fills them (no position reference:
  // the plant side does not know it).
  trace_.time_s.push_back(time_s);
  trace_.gear_position_mm.push_back(o.gear_position_mm);
  trace_.sync_speed_difference_rad_s.push_back(o.sync_speed_difference_rad_s);
  trace_.seat_accel_m_s2.push_back(o.seat_accel_m_s2);
  trace_.sync_friction_torque_Nm.push_back(o.sync_friction_torque_Nm);
  trace_.engine_speed_rpm.push_back(o.engine_speed_rpm);
  trace_.input_shaft_speed_rpm.push_back(o.input_shaft_speed_rpm);
  trace_.sync_request.push_back(sync_request ? 1.0 : 0.0);
  if (!event || (event->event != E::COMPLETED && event->event != E::ABORTED)) return std::nullopt;
  recording_ = false;
  if (event->event == E::ABORTED) return std::nullopt;
  last_ = std::move(trace_);
  clear(trace_);
  try {
    return calib::evaluate_shift(last_, settings_);
  } catch (const std::invalid_argument& e) {  // fewer than 3 samples, non-increasing time
    calib::ShiftCriteria c;
    c.failure = e.what();
    return c;
  }
}

}  // namespace amtcal::bus
