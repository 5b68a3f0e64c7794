#include "amtcal/bus/remote_ecu_simulator.hpp"

#include "amtcal/bus/can_wire_frame.hpp"
#include "amtcal/tcu/can_messages.hpp"

namespace amtcal::bus {

RemoteEcuSimulator::RemoteEcuSimulator(RemoteEcuSignals signals) : signals_(signals) {
  for (auto& e : e2e_) tcu::e2e_p01_sender_init(e);
}

void RemoteEcuSimulator::send(CanChannel& channel, uint32_t index) {
  using tcu::CanSignal;
  const auto message = static_cast<tcu::CanMessage>(index);
  tcu::CanFrame f = tcu::can_frame_for(message);
  auto set = [&](CanSignal s, float v) { tcu::can_encode_signal(f.data, f.dlc, tcu::can_signal(s), v); };
  switch (message) {
    case tcu::CanMessage::EmsEngine:
      set(CanSignal::EngineSpeed, signals_.engine_speed_rpm);
      set(CanSignal::EngineTorque, signals_.engine_torque_Nm);
      break;
    case tcu::CanMessage::EmsPedal:
      set(CanSignal::AcceleratorPedal, signals_.accelerator_pedal_pct);
      break;
    case tcu::CanMessage::EscWheels:
      set(CanSignal::WheelSpeedFL, signals_.wheel_speed_rpm);
      set(CanSignal::WheelSpeedFR, signals_.wheel_speed_rpm);
      set(CanSignal::WheelSpeedRL, signals_.wheel_speed_rpm);
      set(CanSignal::WheelSpeedRR, signals_.wheel_speed_rpm);
      break;
    case tcu::CanMessage::ScuDriver:
      set(CanSignal::SelectorLever, float(signals_.selector_lever));
      set(CanSignal::DrivingMode, float(signals_.driving_mode));
      break;
    case tcu::CanMessage::TcuStatus:
    case tcu::CanMessage::TcuDiag:
      return;  // sent by the TCU
  }
  tcu::e2e_p01_protect(tcu::can_message(message).e2e, e2e_[index], f.data);
  if (channel.write(from_tcu(f), std::chrono::milliseconds(0)).ok()) {
    ++sent_;
  } else {
    ++send_failures_;
  }
}

void RemoteEcuSimulator::step_1ms(CanChannel& channel) {
  for (uint32_t i = 0; i < tcu::kCanRxMessageCount; ++i) {
    if (ms_ % tcu::kCanMessages[i].cycle_time_ms == 0U) send(channel, i);
  }
  ++ms_;
  CanWireFrame wire;
  for (int i = 0; i < 64 && channel.read(wire, std::chrono::milliseconds(0)).ok(); ++i) {
    if (wire.can_id == tcu::can_message(tcu::CanMessage::TcuStatus).can_id) {
      ++tcu_status_;
      tcu::CanFrame f{};
      if (to_tcu(wire, f) == TcuFrameReject::None) last_status_ = f;
    } else if (wire.can_id == tcu::can_message(tcu::CanMessage::TcuDiag).can_id) {
      ++tcu_diag_;
    }
  }
}

}  // namespace amtcal::bus
