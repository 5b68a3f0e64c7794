#include "amtcal/calib/sil/can_bus_synthesizer.hpp"

#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_signal_codec.hpp"

namespace amtcal::calib {

void CanBusSynthesizer::set_silent(tcu::CanMessage m, bool silent) {
  const auto i = static_cast<std::size_t>(m);
  if (i < silent_.size()) silent_[i] = silent;
}

void CanBusSynthesizer::fill(std::uint32_t ms, const BusSignals& v, tcu::TcuInputs& in) {
  using tcu::CanSignal;
  std::uint32_t n = 0U;
  for (std::uint32_t m = 0U; m < tcu::kCanRxMessageCount && n < tcu::kTcuMaxRxFramesPerStep; ++m) {
    const auto msg = static_cast<tcu::CanMessage>(m);
    const tcu::CanMessageDef& def = tcu::kCanMessages[m];
    if ((ms % def.cycle_time_ms) != 0U || silent_[m]) continue;
    tcu::CanFrame f = tcu::can_frame_for(msg);
    const auto put = [&f](CanSignal s, double x) {
      tcu::can_encode_signal(f.data, f.dlc, tcu::can_signal(s), static_cast<float>(x));
    };
    switch (msg) {
      case tcu::CanMessage::EmsEngine:
        put(CanSignal::EngineSpeed, v.engine_speed_rpm);
        put(CanSignal::EngineTorque, v.engine_torque_Nm);
        break;
      case tcu::CanMessage::EmsPedal:
        put(CanSignal::AcceleratorPedal, v.accelerator_pedal_pct);
        break;
      case tcu::CanMessage::EscWheels:
        put(CanSignal::BrakePressed, v.brake_pressed ? 1.0 : 0.0);
        put(CanSignal::WheelSpeedFL, v.wheel_speed_rpm);
        put(CanSignal::WheelSpeedFR, v.wheel_speed_rpm);
        put(CanSignal::WheelSpeedRL, v.wheel_speed_rpm);
        put(CanSignal::WheelSpeedRR, v.wheel_speed_rpm);
        break;
      default:  // the shifter (SCU_Driver)
        put(CanSignal::SelectorLever, static_cast<double>(v.lever));
        put(CanSignal::DrivingMode, static_cast<double>(v.mode));
        put(CanSignal::TipUp, v.tip_up ? 1.0 : 0.0);
        put(CanSignal::TipDown, v.tip_down ? 1.0 : 0.0);
        break;
    }
    tcu::e2e_p01_protect(def.e2e, sender_[m], f.data);
    in.rx_frames[n++] = f;
  }
  in.rx_frame_count = n;
}

}  // namespace amtcal::calib
