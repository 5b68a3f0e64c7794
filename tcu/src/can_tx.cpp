#include "amtcal/tcu/can_tx.hpp"

#include "amtcal/tcu/can_signal_codec.hpp"

namespace amtcal {
namespace tcu {
namespace {

void put(CanFrame& frame, CanSignal signal, float value) {
  can_encode_signal(frame.data, frame.dlc, can_signal(signal), value);
}

float gear_value(Gear g) { return static_cast<float>(static_cast<uint8_t>(g)); }
float flag(bool b) { return b ? 1.0F : 0.0F; }

constexpr uint32_t kDtcNumberMask = 0xFFFFFFU;  ///< a DTC is 3 bytes (ISO 14229-1)

}  // namespace

void can_tx_init(CanTxState& state) {
  for (uint32_t k = 0U; k < kCanTxMessageCount; ++k) {
    e2e_p01_sender_init(state.e2e[k]);
    state.ms_until_due[k] = 0U;
  }
}

void can_pack_tcu_status(const CanTxSignals& signals, E2eP01SenderState& e2e, CanFrame& frame) {
  frame = can_frame_for(CanMessage::TcuStatus);
  put(frame, CanSignal::CurrentGear, gear_value(signals.current_gear));
  put(frame, CanSignal::TargetGear, gear_value(signals.target_gear));
  put(frame, CanSignal::ShiftState, static_cast<float>(signals.shift_state));
  put(frame, CanSignal::TorqueRequest, signals.torque_request_Nm);
  put(frame, CanSignal::TorqueInterventionActive, flag(signals.torque_intervention_active));
  e2e_p01_protect(can_message(CanMessage::TcuStatus).e2e, e2e, frame.data);
}

void can_pack_tcu_diag(const CanTxSignals& signals, E2eP01SenderState& e2e, CanFrame& frame) {
  frame = can_frame_for(CanMessage::TcuDiag);
  put(frame, CanSignal::ActiveDtcCount, static_cast<float>(signals.active_dtc_count));
  put(frame, CanSignal::FaultReaction, static_cast<float>(signals.fault_reaction));
  put(frame, CanSignal::WarningLamp, flag(signals.warning_lamp));
  // Integers wider than a float's 24-bit mantissa could not pass the physical path exactly.
  can_set_raw(frame.data, frame.dlc, can_signal(CanSignal::LatestConfirmedDtc),
              signals.latest_confirmed_dtc & kDtcNumberMask);
  can_set_raw(frame.data, frame.dlc, can_signal(CanSignal::LatestConfirmedDtcStatus),
              signals.latest_confirmed_dtc_status);
  e2e_p01_protect(can_message(CanMessage::TcuDiag).e2e, e2e, frame.data);
}

uint32_t can_tx_step(CanTxState& state, const CanTxSignals& signals, CanFrame (&out)[kCanTxMessageCount]) {
  uint32_t n = 0U;
  for (uint32_t k = 0U; k < kCanTxMessageCount; ++k) {
    if (state.ms_until_due[k] == 0U) {
      const uint32_t m = kCanRxMessageCount + k;
      if (static_cast<CanMessage>(m) == CanMessage::TcuStatus) {
        can_pack_tcu_status(signals, state.e2e[k], out[n]);
      } else {
        can_pack_tcu_diag(signals, state.e2e[k], out[n]);
      }
      ++n;
      state.ms_until_due[k] = kCanMessages[m].cycle_time_ms;
    }
    if (state.ms_until_due[k] > 0U) {
      --state.ms_until_due[k];
    }
  }
  return n;
}

}  // namespace tcu
}  // namespace amtcal
