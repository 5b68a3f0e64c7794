#include "amtcal/bus/node_telemetry.hpp"

#include "amtcal/bus/telemetry_messages.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"

namespace amtcal::bus {
namespace {

constexpr auto kSynchronize = static_cast<uint8_t>(tcu::ShiftState::Synchronize);

amtcal_lcm::shift_event sil_event(double t, int8_t event, int from_gear, int to_gear) {
  amtcal_lcm::shift_event e{};
  e.time_s = t;
  e.event = event;
  e.from_gear = static_cast<int8_t>(from_gear);
  e.to_gear = static_cast<int8_t>(to_gear);
  e.shift_state = -1;  // the synchronizer bench has no state machine
  return e;
}

}  // namespace

TcuNodeTelemetry::TcuNodeTelemetry(LcmPublisher& publisher, uint32_t every_ms)
    : publisher_(publisher), every_ms_(every_ms) {}

void TcuNodeTelemetry::step(uint64_t k, double time_s, const tcu::TcuOutputs& out, const tcu::TcuState& st) {
  const bool sync = out.shift_state == kSynchronize;
  if (every_ms_ > 0U && k % every_ms_ == 0U) {
    TcuShiftTelemetry shift{sync, std::nullopt};
    if (sync) shift.gear_position_ref_mm = static_cast<double>(st.actuator.reference.position_mm);
    publisher_.publish(to_lcm(out, st, shift, time_s));
  }
  const ShiftStatus s{out.shift_state, static_cast<uint8_t>(out.current_gear), static_cast<uint8_t>(out.target_gear),
                      static_cast<uint8_t>(st.shift_kind)};
  if (const auto e = events_detector_.step(time_s, s)) {
    publisher_.publish(*e);
    ++events_;
  }
}

PlantNodeTelemetry::PlantNodeTelemetry(LcmPublisher& publisher, uint32_t every_ms)
    : publisher_(publisher), every_ms_(every_ms) {}

std::optional<calib::ShiftCriteria> PlantNodeTelemetry::step(uint64_t k, const plant::PlantOutputs& truth,
                                                             const ShiftStatus& status) {
  if (every_ms_ > 0U && k % every_ms_ == 0U) publisher_.publish(to_lcm(truth));
  const auto event = detector_.step(truth.time_s, status);
  auto criteria = monitor_.step(truth.time_s, truth, status.shift_state == kSynchronize, event);
  if (criteria) publisher_.publish(to_lcm(*criteria));
  return criteria;
}

void publish_sil_shift(LcmPublisher& publisher, const calib::TraceRecorder& recorder, const calib::ShiftCriteria& c,
                       int from_gear, int to_gear) {
  const calib::ShiftTrace& tr = recorder.shift_trace();
  tcu::TcuState blank{};
  for (std::size_t i = 0; i < tr.size(); ++i) {
    plant::PlantOutputs p{};
    p.time_s = tr.time_s[i];
    p.gear_position_mm = tr.gear_position_mm[i];
    p.sync_speed_difference_rad_s = tr.sync_speed_difference_rad_s[i];
    p.seat_accel_m_s2 = tr.seat_accel_m_s2[i];
    if (!tr.sync_friction_torque_Nm.empty()) p.sync_friction_torque_Nm = tr.sync_friction_torque_Nm[i];
    if (!tr.engine_speed_rpm.empty()) p.engine_speed_rpm = tr.engine_speed_rpm[i];
    if (!tr.input_shaft_speed_rpm.empty()) p.input_shaft_speed_rpm = tr.input_shaft_speed_rpm[i];
    publisher.publish(to_lcm(p));
    TcuShiftTelemetry shift;
    shift.sync_request = !tr.sync_request.empty() && tr.sync_request[i] >= 0.5;
    if (!tr.gear_position_ref_mm.empty()) shift.gear_position_ref_mm = tr.gear_position_ref_mm[i];
    publisher.publish(to_lcm(tcu::safe_outputs(), blank, shift, tr.time_s[i]));
  }
  using E = amtcal_lcm::shift_event;
  if (c.shift_ok) {
    publisher.publish(sil_event(c.t_begin_s, E::SYNC_STARTED, from_gear, to_gear));
    publisher.publish(sil_event(c.t3_begin_s, E::SYNCHRONIZED, from_gear, to_gear));
    publisher.publish(sil_event(c.t_end_s, E::COMPLETED, from_gear, to_gear));
  } else {
    publisher.publish(sil_event(tr.size() > 0 ? tr.time_s.back() : 0.0, E::ABORTED, from_gear, to_gear));
  }
  publisher.publish(to_lcm(c));
}

}  // namespace amtcal::bus
