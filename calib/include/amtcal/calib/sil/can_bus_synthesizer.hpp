// The vehicle's other ECUs on the TCU's CAN bus, synthesized from the plant for SiL: engine
// (speed, torque), pedal, brake/wheel speeds and the shifter, E2E-protected (profile 1) and
// packed by the TCU's own codec at their DBC cycle times — so the TCU's CAN reception, E2E
// checks and timeouts run exactly as in the car. A message can be suppressed (fault scenario
// "CAN message lost").
#ifndef AMTCAL_CALIB_CAN_BUS_SYNTHESIZER_HPP
#define AMTCAL_CALIB_CAN_BUS_SYNTHESIZER_HPP

#include <array>
#include <cstdint>

#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal::calib {

struct BusSignals {
  double engine_speed_rpm = 0.0;
  double engine_torque_Nm = 0.0;
  double accelerator_pedal_pct = 0.0;
  double wheel_speed_rpm = 0.0;
  bool brake_pressed = false;
  tcu::SelectorLever lever = tcu::SelectorLever::Drive;
  tcu::DrivingMode mode = tcu::DrivingMode::Middle;
  bool tip_up = false;  ///< manual shift requests (lever M)
  bool tip_down = false;
};

class CanBusSynthesizer {
 public:
  /// The frames due at step `ms` (cycle times of the DBC) into in.rx_frames / rx_frame_count.
  void fill(std::uint32_t ms, const BusSignals& s, tcu::TcuInputs& in);
  /// Stop (or resume) sending one received message.
  void set_silent(tcu::CanMessage m, bool silent);

 private:
  std::array<tcu::E2eP01SenderState, tcu::kCanRxMessageCount> sender_{};
  std::array<bool, tcu::kCanRxMessageCount> silent_{};
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_CAN_BUS_SYNTHESIZER_HPP
