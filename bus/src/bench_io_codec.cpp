#include "amtcal/bus/bench_io_codec.hpp"

#include <limits>

#include "amtcal/tcu/can_signal_codec.hpp"

namespace amtcal::bus {
namespace {

using S = BenchIoSignal;

tcu::CanFrame frame_for(BenchIoMessage m) {
  const tcu::CanMessageDef& d = bench_io_message(m);
  return tcu::CanFrame{d.can_id, d.dlc, {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U}};
}

void put(tcu::CanFrame& f, S s, float v) { tcu::can_encode_signal(f.data, f.dlc, bench_io_signal(s), v); }
float get(const tcu::CanFrame& f, S s) { return tcu::can_decode_signal(f.data, f.dlc, bench_io_signal(s)).value; }
float flag(bool b) { return b ? 1.0F : 0.0F; }

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

}  // namespace

BenchIoSender::BenchIoSender() {
  for (auto& e : e2e_) tcu::e2e_p01_sender_init(e);
}

tcu::CanFrame BenchIoSender::protect(BenchIoMessage m, tcu::CanFrame f) {
  const auto i = static_cast<uint32_t>(m);
  tcu::e2e_p01_protect(kBenchIoMessages[i].e2e, e2e_[i], f.data);
  return f;
}

std::array<tcu::CanFrame, kBenchIoSensorMessageCount> BenchIoSender::sensor_frames(const tcu::SensorInputs& s) {
  tcu::CanFrame pos = frame_for(BenchIoMessage::Positions);
  put(pos, S::GearPosition, s.gear_position_mm);
  put(pos, S::GatePosition, s.gate_position_mm);
  put(pos, S::ClutchPosition, s.clutch_position_mm);
  tcu::CanFrame spd = frame_for(BenchIoMessage::Speeds);
  put(spd, S::EngineSpeed, s.engine_speed_rpm);
  put(spd, S::InputShaftSpeed, s.input_shaft_speed_rpm);
  put(spd, S::OutputShaftSpeed, s.output_shaft_speed_rpm);
  tcu::CanFrame sup = frame_for(BenchIoMessage::Supply);
  put(sup, S::AccumulatorPressure, s.accumulator_pressure_bar);
  put(sup, S::BatteryVoltage, s.battery_voltage_V);
  put(sup, S::LongitudinalAccel, s.longitudinal_accel_m_s2);
  tcu::CanFrame cur = frame_for(BenchIoMessage::Currents);
  put(cur, S::Pcv1Current, s.pcv1_current_A);
  put(cur, S::Pcv2Current, s.pcv2_current_A);
  put(cur, S::ClutchValveCurrent, s.clutch_valve_current_A);
  return {protect(BenchIoMessage::Positions, pos), protect(BenchIoMessage::Speeds, spd),
          protect(BenchIoMessage::Supply, sup), protect(BenchIoMessage::Currents, cur)};
}

std::array<tcu::CanFrame, kBenchIoActuatorMessageCount> BenchIoSender::actuator_frames(const tcu::TcuOutputs& out) {
  tcu::CanFrame v = frame_for(BenchIoMessage::Valves);
  put(v, S::Sv1On, flag(out.sv1_on));
  put(v, S::Sv2On, flag(out.sv2_on));
  put(v, S::Pcv1Duty, out.pcv1_duty);
  put(v, S::Pcv2Duty, out.pcv2_duty);
  put(v, S::ClutchValveDuty, out.clutch_valve_duty);
  tcu::CanFrame e = frame_for(BenchIoMessage::Engine);
  put(e, S::TorqueInterventionActive, flag(out.torque_intervention_active));
  put(e, S::EngineTorqueRequest, out.engine_torque_request_Nm);
  return {protect(BenchIoMessage::Valves, v), protect(BenchIoMessage::Engine, e)};
}

void decode_sensor_frame(BenchIoMessage m, const tcu::CanFrame& f, tcu::SensorInputs& s) {
  switch (m) {
    case BenchIoMessage::Positions:
      s.gear_position_mm = get(f, S::GearPosition);
      s.gate_position_mm = get(f, S::GatePosition);
      s.clutch_position_mm = get(f, S::ClutchPosition);
      break;
    case BenchIoMessage::Speeds:
      s.engine_speed_rpm = get(f, S::EngineSpeed);
      s.input_shaft_speed_rpm = get(f, S::InputShaftSpeed);
      s.output_shaft_speed_rpm = get(f, S::OutputShaftSpeed);
      break;
    case BenchIoMessage::Supply:
      s.accumulator_pressure_bar = get(f, S::AccumulatorPressure);
      s.battery_voltage_V = get(f, S::BatteryVoltage);
      s.longitudinal_accel_m_s2 = get(f, S::LongitudinalAccel);
      break;
    case BenchIoMessage::Currents:
      s.pcv1_current_A = get(f, S::Pcv1Current);
      s.pcv2_current_A = get(f, S::Pcv2Current);
      s.clutch_valve_current_A = get(f, S::ClutchValveCurrent);
      break;
    case BenchIoMessage::Valves:
    case BenchIoMessage::Engine:
      break;  // actuator frames carry no sensor
  }
}

void invalidate_sensor_message(BenchIoMessage m, tcu::SensorInputs& s) {
  switch (m) {
    case BenchIoMessage::Positions:
      s.gear_position_mm = s.gate_position_mm = s.clutch_position_mm = kNaN;
      break;
    case BenchIoMessage::Speeds:
      s.engine_speed_rpm = s.input_shaft_speed_rpm = s.output_shaft_speed_rpm = kNaN;
      break;
    case BenchIoMessage::Supply:
      s.accumulator_pressure_bar = s.battery_voltage_V = s.longitudinal_accel_m_s2 = kNaN;
      break;
    case BenchIoMessage::Currents:
      s.pcv1_current_A = s.pcv2_current_A = s.clutch_valve_current_A = kNaN;
      break;
    case BenchIoMessage::Valves:
    case BenchIoMessage::Engine:
      break;
  }
}

void decode_actuator_frame(BenchIoMessage m, const tcu::CanFrame& f, tcu::TcuOutputs& out) {
  if (m == BenchIoMessage::Valves) {
    out.sv1_on = get(f, S::Sv1On) > 0.5F;
    out.sv2_on = get(f, S::Sv2On) > 0.5F;
    out.pcv1_duty = get(f, S::Pcv1Duty);
    out.pcv2_duty = get(f, S::Pcv2Duty);
    out.clutch_valve_duty = get(f, S::ClutchValveDuty);
  } else if (m == BenchIoMessage::Engine) {
    out.torque_intervention_active = get(f, S::TorqueInterventionActive) > 0.5F;
    out.engine_torque_request_Nm = get(f, S::EngineTorqueRequest);
  }
}

BenchIoReceiver::BenchIoReceiver(Side side)
    : first_(side == Side::Tcu ? 0U : kBenchIoSensorMessageCount),
      end_(side == Side::Tcu ? kBenchIoSensorMessageCount : kBenchIoMessageCount) {
  for (auto& e : e2e_) tcu::e2e_p01_receiver_init(e);
  for (uint32_t i = 0; i < kBenchIoMessageCount; ++i) {
    ms_since_accepted_[i] = kBenchIoMessages[i].rx_timeout_ms;  // timed out until the first frame
    last_[i] = frame_for(static_cast<BenchIoMessage>(i));
  }
}

bool BenchIoReceiver::receives(uint32_t can_id) const {
  const uint32_t i = bench_io_index(can_id);
  return i >= first_ && i < end_;
}

void BenchIoReceiver::step(const tcu::CanFrame* frames, uint32_t count) {
  for (uint32_t m = first_; m < end_; ++m) {
    const tcu::CanMessageDef& def = kBenchIoMessages[m];
    accepted_now_[m] = false;
    bool any = false;
    for (uint32_t k = 0; k < count; ++k) {
      const tcu::CanFrame& f = frames[k];
      if (f.id != def.can_id) continue;
      any = true;
      if (f.dlc != def.dlc) {  // ignored; the E2E state is not touched
        ++counters_.wrong_dlc;
        continue;
      }
      const tcu::E2eP01Status st = tcu::e2e_p01_check(def.e2e, e2e_[m], true, f.data, f.dlc);
      if (tcu::e2e_p01_data_usable(st)) {
        last_[m] = f;
        accepted_now_[m] = true;
        seen_[m] = true;
        ++counters_.accepted;
      } else if (st == tcu::E2eP01Status::WrongCrc) {
        ++counters_.crc_errors;
      } else if (st == tcu::E2eP01Status::WrongSequence) {
        ++counters_.sequence_errors;
      } else if (st == tcu::E2eP01Status::Repeated) {
        ++counters_.repeated;
      }
    }
    if (!any) tcu::e2e_p01_check(def.e2e, e2e_[m], false, nullptr, 0U);
    if (accepted_now_[m]) {
      ms_since_accepted_[m] = 0U;
    } else if (ms_since_accepted_[m] < def.rx_timeout_ms) {
      ++ms_since_accepted_[m];
      if (ms_since_accepted_[m] == def.rx_timeout_ms && seen_[m]) ++counters_.timeouts;
    }
  }
}

bool BenchIoReceiver::fresh(BenchIoMessage m) const {
  const auto i = static_cast<uint32_t>(m);
  return ms_since_accepted_[i] < kBenchIoMessages[i].rx_timeout_ms;
}

bool BenchIoReceiver::accepted_this_step(BenchIoMessage m) const { return accepted_now_[static_cast<uint32_t>(m)]; }

bool BenchIoReceiver::all_seen() const {
  for (uint32_t m = first_; m < end_; ++m) {
    if (!seen_[m]) return false;
  }
  return true;
}

const tcu::CanFrame& BenchIoReceiver::last_accepted(BenchIoMessage m) const { return last_[static_cast<uint32_t>(m)]; }

}  // namespace amtcal::bus
