// AUTOSAR E2E profile 1 (E2E library, data-ID mode "both") for classic CAN frames.
//
// Layout used on the amtcal bus (docs/CAN.md): byte 0 holds the CRC (CRC offset 0 bits),
// the low nibble of byte 1 the alive counter (counter offset 8 bits). The CRC is CRC-8 with
// the SAE J1850 polynomial 0x1D, start value 0x00 and final XOR 0x00, computed first over
// the data ID's low byte, then its high byte, then every payload byte except the CRC byte.
// The counter runs 0..14 and wraps to 0; 15 is never sent.
//
// The receiver follows E2E_P01Check: INITIAL on the first good frame, OK for counter delta 1,
// OK_SOME_LOST for 1 < delta <= max delta (every check call first widens the allowed delta
// by one, so right after a good frame MaxDeltaCounterInit = 2 accepts jumps up to 3, as the
// AUTOSAR definition of MaxDeltaCounterInit says), REPEATED for delta 0, WRONG_SEQUENCE beyond, NO_NEW_DATA when no
// frame came, WRONG_CRC (the "error" state) when the CRC does not match or the frame is
// malformed (wrong length, counter value 15).
#ifndef AMTCAL_TCU_E2E_PROFILE1_HPP
#define AMTCAL_TCU_E2E_PROFILE1_HPP

#include <cstdint>

namespace amtcal {
namespace tcu {

constexpr uint8_t kE2eP01CounterModulo = 15U;  ///< counter values 0..14
constexpr uint8_t kE2eP01MaxDeltaLimit = 14U;  ///< saturation of the growing max delta
constexpr uint32_t kE2eP01CrcByte = 0U;
constexpr uint32_t kE2eP01CounterByte = 1U;

struct E2eP01Config {
  uint16_t data_id;                ///< unique per message, never transmitted
  uint8_t data_length_bytes;       ///< protected length = DLC (2..8 on classic CAN)
  uint8_t max_delta_counter_init;  ///< largest accepted counter jump right after a good frame
};

enum class E2eP01Status : uint8_t {
  Initial = 0U,        ///< first valid frame after init: counter not yet judged
  Ok = 1U,             ///< counter + 1, CRC good
  OkSomeLost = 2U,     ///< counter jumped by 2..max delta: some frames lost, data usable
  Repeated = 3U,       ///< same counter again: stale data
  WrongSequence = 4U,  ///< counter jumped too far: data unusable
  NoNewData = 5U,      ///< no frame this cycle
  WrongCrc = 6U,       ///< CRC mismatch or malformed frame: the "error" state
};

/// True for the statuses whose data may be used (Initial, Ok, OkSomeLost).
constexpr bool e2e_p01_data_usable(E2eP01Status s) {
  return (s == E2eP01Status::Initial) || (s == E2eP01Status::Ok) || (s == E2eP01Status::OkSomeLost);
}

struct E2eP01SenderState {
  uint8_t counter;  ///< counter of the next frame, 0..14
};

struct E2eP01ReceiverState {
  uint8_t last_valid_counter;
  uint8_t max_delta_counter;
  uint8_t no_new_or_repeated_data_counter;  ///< saturates at 14
  uint8_t lost_data;                        ///< frames lost at the last OkSomeLost
  bool wait_for_first_data;
  E2eP01Status status;
};

/// CRC as profile 1 defines it, over data ID and data[0..length-1] without byte 0.
uint8_t e2e_p01_crc(uint16_t data_id, const uint8_t* data, uint32_t length);

void e2e_p01_sender_init(E2eP01SenderState& state);

/// Writes counter and CRC into data (length = config.data_length_bytes), then advances
/// the counter. The payload bytes must already be packed.
void e2e_p01_protect(const E2eP01Config& config, E2eP01SenderState& state, uint8_t* data);

void e2e_p01_receiver_init(E2eP01ReceiverState& state);

/// Judges one reception cycle. new_data: a frame with this message's ID arrived; length:
/// its DLC. Returns (and stores) the status.
E2eP01Status e2e_p01_check(const E2eP01Config& config, E2eP01ReceiverState& state, bool new_data, const uint8_t* data,
                           uint32_t length);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_E2E_PROFILE1_HPP
