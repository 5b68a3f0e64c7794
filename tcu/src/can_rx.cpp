#include "amtcal/tcu/can_rx.hpp"

#include "amtcal/tcu/can_signal_codec.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint16_t kMsMax = 0xFFFFU;
constexpr uint32_t kCountMax = 0xFFFFFFFFU;
constexpr uint32_t kMaxSignalsPerMessage = 8U;

void count(uint32_t& counter, uint32_t amount) {
  counter = (counter > (kCountMax - amount)) ? kCountMax : (counter + amount);
}

void tick(uint16_t& ms) {
  if (ms < kMsMax) {
    ++ms;
  }
}

/// Index of the received message with this identifier, or kCanRxMessageCount.
uint32_t rx_index_of(uint32_t can_id) {
  for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
    if (kCanMessages[m].can_id == can_id) {
      return m;
    }
  }
  return kCanRxMessageCount;
}

/// Decodes the payload signals of the message and reports whether all are in range. The
/// first two signals, CRC and alive counter, were already judged by the E2E check.
/// Bounded by kMaxSignalsPerMessage.
constexpr uint32_t kE2eSignalsPerMessage = 2U;
bool decode_all(const CanMessageDef& def, const CanFrame& frame, float (&values)[kMaxSignalsPerMessage]) {
  bool all_in_range = true;
  for (uint32_t k = kE2eSignalsPerMessage; (k < def.signal_count) && (k < kMaxSignalsPerMessage); ++k) {
    const CanDecodedValue v = can_decode_signal(frame.data, frame.dlc, kCanSignals[def.first_signal + k]);
    values[k] = v.value;
    all_in_range = all_in_range && v.in_range;
  }
  return all_in_range;
}

/// Position of a signal inside its message's value array.
uint32_t slot(CanMessage message, CanSignal signal) {
  return static_cast<uint32_t>(signal) - static_cast<uint32_t>(can_message(message).first_signal);
}

bool as_bool(float value) { return value > 0.5F; }

void store(CanRxState& state, CanMessage message, const float (&v)[kMaxSignalsPerMessage]) {
  switch (message) {
    case CanMessage::EmsEngine:
      state.can.engine_speed_rpm = v[slot(message, CanSignal::EngineSpeed)];
      state.can.engine_torque_Nm = v[slot(message, CanSignal::EngineTorque)];
      break;
    case CanMessage::EmsPedal:
      state.can.accelerator_pedal_pct = v[slot(message, CanSignal::AcceleratorPedal)];
      break;
    case CanMessage::EscWheels:
      state.can.brake_pressed = as_bool(v[slot(message, CanSignal::BrakePressed)]);
      state.can.wheel_speed_front_left_rpm = v[slot(message, CanSignal::WheelSpeedFL)];
      state.can.wheel_speed_front_right_rpm = v[slot(message, CanSignal::WheelSpeedFR)];
      state.can.wheel_speed_rear_left_rpm = v[slot(message, CanSignal::WheelSpeedRL)];
      state.can.wheel_speed_rear_right_rpm = v[slot(message, CanSignal::WheelSpeedRR)];
      break;
    case CanMessage::ScuDriver:
      // In range (checked before), so the casts map onto defined enumerators.
      state.driver.lever = static_cast<SelectorLever>(static_cast<uint8_t>(v[slot(message, CanSignal::SelectorLever)]));
      state.driver.mode = static_cast<DrivingMode>(static_cast<uint8_t>(v[slot(message, CanSignal::DrivingMode)]));
      state.driver.tip_up = as_bool(v[slot(message, CanSignal::TipUp)]);
      state.driver.tip_down = as_bool(v[slot(message, CanSignal::TipDown)]);
      break;
    case CanMessage::TcuStatus:
    case CanMessage::TcuDiag:
    default:
      break;
  }
}

void receive(CanRxState& state, uint32_t m, const CanFrame& frame) {
  CanRxMessageStatus& st = state.message[m];
  const CanMessageDef& def = kCanMessages[m];
  st.ms_since_frame = 0U;
  const E2eP01Status status = e2e_p01_check(def.e2e, st.e2e, true, frame.data, frame.dlc);
  switch (status) {
    case E2eP01Status::WrongCrc:
      count(st.crc_errors, 1U);
      st.rejected_this_step = true;
      st.valid = false;
      return;
    case E2eP01Status::WrongSequence:
      count(st.sequence_errors, 1U);
      st.rejected_this_step = true;
      st.valid = false;
      return;
    case E2eP01Status::Repeated:
      count(st.repeated_frames, 1U);
      st.valid = false;
      return;
    case E2eP01Status::OkSomeLost:
      count(st.lost_frames, st.e2e.lost_data);
      break;
    case E2eP01Status::Initial:
    case E2eP01Status::Ok:
    case E2eP01Status::NoNewData:
    default:
      break;
  }
  float values[kMaxSignalsPerMessage] = {0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F};
  if (!decode_all(def, frame, values)) {
    count(st.range_errors, 1U);
    st.rejected_this_step = true;
    st.valid = false;
    return;
  }
  store(state, static_cast<CanMessage>(m), values);
  st.ms_since_accepted = 0U;
  st.accepted_this_step = true;
  st.timed_out = false;
  st.valid = true;
}

}  // namespace

void can_rx_init(CanRxState& state) {
  for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
    CanRxMessageStatus& st = state.message[m];
    e2e_p01_receiver_init(st.e2e);
    st.ms_since_frame = 0U;
    st.ms_since_accepted = 0U;
    st.valid = false;
    st.timed_out = false;
    st.rejected_this_step = false;
    st.accepted_this_step = false;
    st.crc_errors = 0U;
    st.sequence_errors = 0U;
    st.repeated_frames = 0U;
    st.lost_frames = 0U;
    st.range_errors = 0U;
    st.timeouts = 0U;
  }
  state.can = CanInputs{0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, false, false, false, false};
  state.driver = DriverInputs{SelectorLever::Neutral, DrivingMode::Middle, false, false};
  state.driver_message_valid = false;
  state.unknown_frames = 0U;
  state.dropped_frames = 0U;
}

void can_rx_step(CanRxState& state, const CanFrame* frames, uint32_t frame_count) {
  bool got_frame[kCanRxMessageCount] = {false, false, false, false};
  for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
    state.message[m].rejected_this_step = false;
    state.message[m].accepted_this_step = false;
  }
  const uint32_t n = (frames == nullptr) ? 0U : frame_count;
  if (n > kCanRxMaxFramesPerStep) {
    count(state.dropped_frames, n - kCanRxMaxFramesPerStep);
  }
  for (uint32_t f = 0U; (f < n) && (f < kCanRxMaxFramesPerStep); ++f) {
    const uint32_t m = rx_index_of(frames[f].id);
    if (m >= kCanRxMessageCount) {
      count(state.unknown_frames, 1U);
    } else {
      receive(state, m, frames[f]);
      got_frame[m] = true;
    }
  }
  for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
    CanRxMessageStatus& st = state.message[m];
    const CanMessageDef& def = kCanMessages[m];
    if (!got_frame[m]) {
      tick(st.ms_since_frame);
      // One NoNewData check per expected cycle without a frame.
      if ((def.cycle_time_ms > 0U) && ((st.ms_since_frame % def.cycle_time_ms) == 0U)) {
        static_cast<void>(e2e_p01_check(def.e2e, st.e2e, false, nullptr, 0U));
      }
    }
    if (!st.accepted_this_step) {
      tick(st.ms_since_accepted);
    }
    if (st.ms_since_accepted >= def.rx_timeout_ms) {
      if (!st.timed_out) {
        count(st.timeouts, 1U);
      }
      st.timed_out = true;
      st.valid = false;
    }
  }
  state.can.engine_message_valid = state.message[static_cast<uint32_t>(CanMessage::EmsEngine)].valid;
  state.can.pedal_message_valid = state.message[static_cast<uint32_t>(CanMessage::EmsPedal)].valid;
  state.can.brake_message_valid = state.message[static_cast<uint32_t>(CanMessage::EscWheels)].valid;
  state.driver_message_valid = state.message[static_cast<uint32_t>(CanMessage::ScuDriver)].valid;
  if (!state.driver_message_valid) {
    // A stale tip request must never be taken for a new one.
    state.driver.tip_up = false;
    state.driver.tip_down = false;
  }
}

}  // namespace tcu
}  // namespace amtcal
