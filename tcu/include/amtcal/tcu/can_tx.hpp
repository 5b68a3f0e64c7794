// CAN transmission: TCU_Status every 10 ms and TCU_Diag every 100 ms, packed per the DBC
// and protected with E2E profile 1 (alive counter + CRC).
#ifndef AMTCAL_TCU_CAN_TX_HPP
#define AMTCAL_TCU_CAN_TX_HPP

#include <cstdint>

#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

constexpr uint32_t kCanTxMessageCount = kCanMessageCount - kCanRxMessageCount;

/// What the TCU reports on the bus.
struct CanTxSignals {
  Gear current_gear;
  Gear target_gear;
  uint8_t shift_state;
  float torque_request_Nm;
  bool torque_intervention_active;
  uint8_t active_dtc_count;
  uint8_t fault_reaction;  ///< FaultReaction level, 0..5
  bool warning_lamp;
  uint32_t latest_confirmed_dtc;        ///< 3-byte DTC, 0 = none since the last clear
  uint8_t latest_confirmed_dtc_status;  ///< its ISO 14229-1 status byte
};

struct CanTxState {
  E2eP01SenderState e2e[kCanTxMessageCount];
  uint16_t ms_until_due[kCanTxMessageCount];
};

/// Both messages are due in the first step.
void can_tx_init(CanTxState& state);

/// Packs TCU_Status from the signals into frame (counter and CRC included).
void can_pack_tcu_status(const CanTxSignals& signals, E2eP01SenderState& e2e, CanFrame& frame);
void can_pack_tcu_diag(const CanTxSignals& signals, E2eP01SenderState& e2e, CanFrame& frame);

/// One 1 ms step: fills out[0..n-1] with the frames due now and returns n.
uint32_t can_tx_step(CanTxState& state, const CanTxSignals& signals, CanFrame (&out)[kCanTxMessageCount]);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CAN_TX_HPP
