// Bit-level packing of CAN signals on plain byte arrays, as a DBC describes them:
// start bit, length, byte order (Intel = little endian, start bit is the LSB; Motorola =
// big endian, start bit is the MSB in the DBC's "sawtooth" numbering), sign, and the linear
// scaling physical = raw * factor + offset with a physical range [minimum, maximum].
// No heap; every loop runs at most over the signal length (<= 32 bits).
#ifndef AMTCAL_TCU_CAN_SIGNAL_CODEC_HPP
#define AMTCAL_TCU_CAN_SIGNAL_CODEC_HPP

#include <cstdint>

#include "amtcal/tcu/can_frame.hpp"  // kCanMaxDlc

namespace amtcal {
namespace tcu {

constexpr uint32_t kCanMaxSignalBits = 32U;  ///< longest signal the codec packs

enum class CanByteOrder : uint8_t { Intel = 0U, Motorola = 1U };

/// One signal as the DBC defines it (SG_ line). name points to a string literal.
struct CanSignalDef {
  const char* name;
  uint8_t start_bit;
  uint8_t length_bits;
  CanByteOrder byte_order;
  bool is_signed;
  float factor;
  float offset;
  float minimum;  ///< physical
  float maximum;  ///< physical
};

/// A decoded physical value; in_range is false when the raw value maps outside
/// [minimum, maximum] (value is then clamped) or the signal does not fit the frame.
struct CanDecodedValue {
  float value;
  bool in_range;
};

/// Raw bits of a signal (not sign-extended). 0 when the signal does not fit into dlc bytes.
uint32_t can_get_raw(const uint8_t* data, uint32_t dlc, const CanSignalDef& signal);

/// Writes the low length_bits of raw; other bits of the frame are untouched. Nothing is
/// written when the signal does not fit into dlc bytes.
void can_set_raw(uint8_t* data, uint32_t dlc, const CanSignalDef& signal, uint32_t raw);

/// raw -> physical (sign extension for signed signals), range-checked.
CanDecodedValue can_decode_signal(const uint8_t* data, uint32_t dlc, const CanSignalDef& signal);

/// physical -> raw: clamped to [minimum, maximum] (non-finite values encode the value of
/// that range nearest to zero), rounded to the nearest raw step, written into data.
void can_encode_signal(uint8_t* data, uint32_t dlc, const CanSignalDef& signal, float physical);

/// True if every bit of the signal lies inside dlc bytes and its length is 1..32.
bool can_signal_fits(const CanSignalDef& signal, uint32_t dlc);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CAN_SIGNAL_CODEC_HPP
