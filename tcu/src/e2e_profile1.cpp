#include "amtcal/tcu/e2e_profile1.hpp"

#include "amtcal/tcu/crc8_sae_j1850.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint8_t kCounterMask = 0x0FU;
constexpr uint32_t kMinLength = 2U;  // CRC byte + counter byte
constexpr uint32_t kMaxLength = 8U;  // classic CAN

void saturating_increment(uint8_t& value) {
  if (value < kE2eP01MaxDeltaLimit) {
    ++value;
  }
}

}  // namespace

uint8_t e2e_p01_crc(uint16_t data_id, const uint8_t* data, uint32_t length) {
  // Data-ID mode "both": low byte, then high byte; start value 0x00, no final XOR.
  const uint8_t id_bytes[2] = {static_cast<uint8_t>(data_id & 0xFFU), static_cast<uint8_t>(data_id >> 8U)};
  uint8_t crc = crc8_j1850_update(0x00U, id_bytes, 2U);
  if ((data != nullptr) && (length > 1U)) {
    crc = crc8_j1850_update(crc, &data[kE2eP01CrcByte + 1U], length - 1U);
  }
  return crc;
}

void e2e_p01_sender_init(E2eP01SenderState& state) { state.counter = 0U; }

void e2e_p01_protect(const E2eP01Config& config, E2eP01SenderState& state, uint8_t* data) {
  const uint32_t length = config.data_length_bytes;
  if ((data == nullptr) || (length < kMinLength) || (length > kMaxLength)) {
    return;
  }
  const uint8_t counter = static_cast<uint8_t>(state.counter % kE2eP01CounterModulo);
  data[kE2eP01CounterByte] =
      static_cast<uint8_t>((data[kE2eP01CounterByte] & static_cast<uint8_t>(~kCounterMask)) | counter);
  data[kE2eP01CrcByte] = e2e_p01_crc(config.data_id, data, length);
  state.counter = static_cast<uint8_t>((counter + 1U) % kE2eP01CounterModulo);
}

void e2e_p01_receiver_init(E2eP01ReceiverState& state) {
  state.last_valid_counter = 0U;
  state.max_delta_counter = 0U;
  state.no_new_or_repeated_data_counter = 0U;
  state.lost_data = 0U;
  state.wait_for_first_data = true;
  state.status = E2eP01Status::NoNewData;
}

E2eP01Status e2e_p01_check(const E2eP01Config& config, E2eP01ReceiverState& state, bool new_data, const uint8_t* data,
                           uint32_t length) {
  // Every cycle widens the accepted jump by one (frames may have been lost meanwhile).
  saturating_increment(state.max_delta_counter);
  if (!new_data) {
    saturating_increment(state.no_new_or_repeated_data_counter);
    state.status = E2eP01Status::NoNewData;
    return state.status;
  }
  if ((data == nullptr) || (length != config.data_length_bytes) || (length < kMinLength) || (length > kMaxLength)) {
    state.status = E2eP01Status::WrongCrc;
    return state.status;
  }
  const uint8_t received_counter = static_cast<uint8_t>(data[kE2eP01CounterByte] & kCounterMask);
  if ((data[kE2eP01CrcByte] != e2e_p01_crc(config.data_id, data, length)) ||
      (received_counter >= kE2eP01CounterModulo)) {
    state.status = E2eP01Status::WrongCrc;
    return state.status;
  }
  if (state.wait_for_first_data) {
    state.wait_for_first_data = false;
    state.max_delta_counter = config.max_delta_counter_init;
    state.last_valid_counter = received_counter;
    state.status = E2eP01Status::Initial;
    return state.status;
  }
  const uint8_t delta =
      static_cast<uint8_t>((static_cast<uint32_t>(received_counter) + kE2eP01CounterModulo - state.last_valid_counter) %
                           kE2eP01CounterModulo);
  if (delta == 0U) {
    saturating_increment(state.no_new_or_repeated_data_counter);
    state.status = E2eP01Status::Repeated;
  } else if (delta == 1U) {
    state.max_delta_counter = config.max_delta_counter_init;
    state.last_valid_counter = received_counter;
    state.lost_data = 0U;
    state.no_new_or_repeated_data_counter = 0U;
    state.status = E2eP01Status::Ok;
  } else if (delta <= state.max_delta_counter) {
    state.max_delta_counter = config.max_delta_counter_init;
    state.last_valid_counter = received_counter;
    state.lost_data = static_cast<uint8_t>(delta - 1U);
    state.no_new_or_repeated_data_counter = 0U;
    state.status = E2eP01Status::OkSomeLost;
  } else {
    // Resynchronize on this counter so the next in-sequence frame is accepted again.
    state.last_valid_counter = received_counter;
    state.max_delta_counter = config.max_delta_counter_init;
    state.no_new_or_repeated_data_counter = 0U;
    state.status = E2eP01Status::WrongSequence;
  }
  return state.status;
}

}  // namespace tcu
}  // namespace amtcal
