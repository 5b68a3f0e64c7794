// The TCU's bus partners for a node run without a vehicle: the engine ECU (EMS_Engine,
// EMS_Pedal, 10 ms), the brake ECU (ESC_Wheels, 20 ms) and the selector unit (SCU_Driver,
// 20 ms) send constant signals at their DBC cycle times with E2E protection; frames from
// the TCU are read and counted.
#ifndef AMTCAL_BUS_REMOTE_ECU_SIMULATOR_HPP
#define AMTCAL_BUS_REMOTE_ECU_SIMULATOR_HPP

#include <cstdint>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"

namespace amtcal::bus {

struct RemoteEcuSignals {
  float engine_speed_rpm = 1500.0F;
  float engine_torque_Nm = 60.0F;
  float accelerator_pedal_pct = 30.0F;
  float wheel_speed_rpm = 300.0F;
  uint8_t selector_lever = 3U;  ///< Drive
  uint8_t driving_mode = 1U;    ///< Middle
};

class RemoteEcuSimulator {
 public:
  explicit RemoteEcuSimulator(RemoteEcuSignals signals = {});

  /// One millisecond: sends what is due, reads everything the TCU sent.
  void step_1ms(CanChannel& channel);

  uint64_t frames_sent() const { return sent_; }
  uint64_t send_failures() const { return send_failures_; }
  uint64_t tcu_status_frames() const { return tcu_status_; }
  uint64_t tcu_diag_frames() const { return tcu_diag_; }
  const tcu::CanFrame& last_tcu_status() const { return last_status_; }

 private:
  void send(CanChannel& channel, uint32_t message_index);

  RemoteEcuSignals signals_;
  tcu::E2eP01SenderState e2e_[4]{};
  uint64_t ms_ = 0, sent_ = 0, send_failures_ = 0, tcu_status_ = 0, tcu_diag_ = 0;
  tcu::CanFrame last_status_{};
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_REMOTE_ECU_SIMULATOR_HPP
