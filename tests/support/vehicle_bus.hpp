// The vehicle-bus side of the TCU's test doubles (host code, no heap): the engine, brake and
// shifter ECUs sending their E2E-protected frames at their DBC cycle times.
#ifndef AMTCAL_TESTS_SUPPORT_VEHICLE_BUS_HPP
#define AMTCAL_TESTS_SUPPORT_VEHICLE_BUS_HPP

#include <cstdint>

#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_signal_codec.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {
namespace testing_support {

/// The engine, brake and shifter ECUs: E2E-protected frames at their DBC cycle times.
struct VehicleBus {
  E2eP01SenderState sender[kCanRxMessageCount] = {};
  bool engine_ecu_alive = true;
  bool corrupt_engine_crc = false;  ///< fault injection: EMS frames with a wrong CRC

  struct Signals {
    float engine_speed_rpm, engine_torque_Nm, pedal_pct, wheel_rpm;
    bool brake;
    SelectorLever lever;
    DrivingMode mode;
  };

  /// Frames due at step number ms (ms % cycle == 0) into out; returns how many.
  uint32_t fill(uint32_t ms, const Signals& v, CanFrame (&out)[kTcuMaxRxFramesPerStep]) {
    uint32_t n = 0U;
    for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
      const CanMessage msg = static_cast<CanMessage>(m);
      const CanMessageDef& def = kCanMessages[m];
      if ((ms % def.cycle_time_ms) != 0U) continue;
      const bool ems = (msg == CanMessage::EmsEngine) || (msg == CanMessage::EmsPedal);
      if (ems && !engine_ecu_alive) continue;
      CanFrame f = can_frame_for(msg);
      auto put = [&f](CanSignal s, float x) { can_encode_signal(f.data, f.dlc, can_signal(s), x); };
      switch (msg) {
        case CanMessage::EmsEngine:
          put(CanSignal::EngineSpeed, v.engine_speed_rpm);
          put(CanSignal::EngineTorque, v.engine_torque_Nm);
          break;
        case CanMessage::EmsPedal:
          put(CanSignal::AcceleratorPedal, v.pedal_pct);
          break;
        case CanMessage::EscWheels:
          put(CanSignal::BrakePressed, v.brake ? 1.0F : 0.0F);
          put(CanSignal::WheelSpeedFL, v.wheel_rpm);
          put(CanSignal::WheelSpeedFR, v.wheel_rpm);
          put(CanSignal::WheelSpeedRL, v.wheel_rpm);
          put(CanSignal::WheelSpeedRR, v.wheel_rpm);
          break;
        default:
          put(CanSignal::SelectorLever, static_cast<float>(v.lever));
          put(CanSignal::DrivingMode, static_cast<float>(v.mode));
          break;
      }
      e2e_p01_protect(def.e2e, sender[m], f.data);
      if (ems && corrupt_engine_crc) f.data[0] = static_cast<uint8_t>(f.data[0] ^ 0x5AU);
      out[n++] = f;
    }
    return n;
  }
};

}  // namespace testing_support
}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TESTS_SUPPORT_VEHICLE_BUS_HPP
