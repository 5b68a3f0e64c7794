// Test and benchmark driver for the shift-management units: a simulated vehicle bus (the
// engine, brake and shifter ECUs sending their E2E-protected frames at their DBC cycle
// times) and sensor values of a car accelerating gently in a fixed gear. Host code.
#ifndef AMTCAL_TESTS_TCU_SHIFT_MANAGEMENT_DRIVER_HPP
#define AMTCAL_TESTS_TCU_SHIFT_MANAGEMENT_DRIVER_HPP

#include <cstdint>

#include "amtcal/tcu/can_signal_codec.hpp"
#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/shift_management.hpp"

namespace amtcal {
namespace tcu {
namespace testing_support {

struct SimulatedVehicle {
  E2eP01SenderState sender[kCanRxMessageCount] = {};
  CanFrame frames[kCanRxMessageCount] = {};
  bool engine_ecu_alive = true;
  float vehicle_speed_kmh = 40.0F;
  float accel_kmh_per_s = 1.0F;
  float pedal_pct = 30.0F;
  float engine_torque_Nm = 60.0F;
  DrivingMode mode = DrivingMode::Middle;
  Gear gear = Gear::Second;
  float pressure_bar = 40.0F;

  /// Fills in for step number ms (frames due at ms % cycle == 0).
  void inputs(uint32_t ms, ShiftManagementInputs& in) {
    vehicle_speed_kmh += accel_kmh_per_s * kStepTime_s;
    const float n1 = input_speed_rpm_in_gear(gear, vehicle_speed_kmh);
    const float n2 = (gear_ratio(gear) > 0.0F) ? (n1 / gear_ratio(gear)) : 0.0F;
    const float wheel_rpm = n2 / kFinalDriveRatio;
    uint32_t n = 0U;
    for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
      const CanMessageDef& def = kCanMessages[m];
      if ((ms % def.cycle_time_ms) != 0U) {
        continue;
      }
      if ((static_cast<CanMessage>(m) == CanMessage::EmsEngine || static_cast<CanMessage>(m) == CanMessage::EmsPedal) &&
          !engine_ecu_alive) {
        continue;
      }
      CanFrame f = can_frame_for(static_cast<CanMessage>(m));
      auto put = [&f](CanSignal s, float v) { can_encode_signal(f.data, f.dlc, can_signal(s), v); };
      switch (static_cast<CanMessage>(m)) {
        case CanMessage::EmsEngine:
          put(CanSignal::EngineSpeed, n1);
          put(CanSignal::EngineTorque, engine_torque_Nm);
          break;
        case CanMessage::EmsPedal:
          put(CanSignal::AcceleratorPedal, pedal_pct);
          break;
        case CanMessage::EscWheels:
          put(CanSignal::WheelSpeedFL, wheel_rpm);
          put(CanSignal::WheelSpeedFR, wheel_rpm);
          put(CanSignal::WheelSpeedRL, wheel_rpm);
          put(CanSignal::WheelSpeedRR, wheel_rpm);
          break;
        default:
          put(CanSignal::SelectorLever, static_cast<float>(SelectorLever::Drive));
          put(CanSignal::DrivingMode, static_cast<float>(mode));
          break;
      }
      e2e_p01_protect(def.e2e, sender[m], f.data);
      frames[n++] = f;
    }
    in.rx_frames = frames;
    in.rx_frame_count = n;
    in.sensors = SensorInputs{is_forward_gear(gear) ? 31.0F : 20.0F, 15.0F, 0.0F, n1, n1, n2, pressure_bar,
                              0.0F, 0.0F, 0.0F, 13.5F, 0.3F};
    in.sensor_value_replaced = false;
    in.hardwired_driver = DriverInputs{SelectorLever::Drive, mode, false, false};
    in.engaged_gear = gear;
    in.shift_active = false;
    in.shift_elapsed_ms = 0U;
    in.shift_finished = false;
    in.shift_timed_out = false;
    in.shift_state = 0U;
    for (uint32_t k = 0U; k < kValveCount; ++k) {
      in.valve_command_A[k] = 0.0F;
    }
    in.engine_torque_request_Nm = 0.0F;
    in.torque_intervention_active = false;
    in.step_overrun = false;
  }
};

}  // namespace testing_support
}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TESTS_TCU_SHIFT_MANAGEMENT_DRIVER_HPP
