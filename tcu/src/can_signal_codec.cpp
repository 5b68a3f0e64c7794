#include "amtcal/tcu/can_signal_codec.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint32_t kBitsPerByte = 8U;

/// The frame as one 64-bit word: Intel = little endian (byte 0 is bits 0..7), Motorola =
/// big endian (byte 0 is bits 56..63). Only the dlc bytes are read.
uint64_t load_word(const uint8_t* data, uint32_t dlc, CanByteOrder order) {
  uint8_t b[kCanMaxDlc] = {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U};
  for (uint32_t i = 0U; (i < dlc) && (i < kCanMaxDlc); ++i) {
    b[i] = data[i];
  }
  uint64_t word = 0U;
  for (uint32_t i = 0U; i < kCanMaxDlc; ++i) {  // constant bounds: unrolled by the compiler
    const uint32_t shift = (order == CanByteOrder::Intel) ? (i * kBitsPerByte) : ((7U - i) * kBitsPerByte);
    word |= static_cast<uint64_t>(b[i]) << shift;
  }
  return word;
}

void store_word(uint8_t* data, uint32_t dlc, CanByteOrder order, uint64_t word) {
  for (uint32_t i = 0U; (i < dlc) && (i < kCanMaxDlc); ++i) {
    const uint32_t shift = (order == CanByteOrder::Intel) ? (i * kBitsPerByte) : ((7U - i) * kBitsPerByte);
    data[i] = static_cast<uint8_t>((word >> shift) & 0xFFU);
  }
}

/// Index of the signal's LSB in that word. Intel: the DBC start bit. Motorola: the start
/// bit is the MSB at bit (start % 8) of byte start / 8, i.e. word bit
/// (7 - start / 8) * 8 + start % 8; the LSB lies length - 1 below (the signal must fit).
uint32_t lsb_index(const CanSignalDef& s) {
  if (s.byte_order == CanByteOrder::Intel) {
    return s.start_bit;
  }
  const uint32_t msb = ((7U - (static_cast<uint32_t>(s.start_bit) / kBitsPerByte)) * kBitsPerByte) +
                       (static_cast<uint32_t>(s.start_bit) % kBitsPerByte);
  return msb - (static_cast<uint32_t>(s.length_bits) - 1U);
}

uint32_t mask_of(uint32_t length_bits) { return (length_bits >= 32U) ? 0xFFFFFFFFU : ((1U << length_bits) - 1U); }

/// Signed raw value as a float (two's complement over length_bits).
float raw_to_float(uint32_t raw, const CanSignalDef& s) {
  if (s.is_signed && (s.length_bits > 0U) && (s.length_bits <= kCanMaxSignalBits)) {
    const uint32_t sign_bit = 1U << (static_cast<uint32_t>(s.length_bits) - 1U);
    if ((raw & sign_bit) != 0U) {
      const int64_t span = static_cast<int64_t>(1) << static_cast<uint32_t>(s.length_bits);
      return static_cast<float>(static_cast<int64_t>(raw) - span);
    }
  }
  return static_cast<float>(raw);
}

}  // namespace

bool can_signal_fits(const CanSignalDef& signal, uint32_t dlc) {
  const uint32_t length = signal.length_bits;
  const uint32_t start = signal.start_bit;
  if ((length == 0U) || (length > kCanMaxSignalBits) || (dlc > kCanMaxDlc) || (start >= (dlc * kBitsPerByte))) {
    return false;
  }
  if (signal.byte_order == CanByteOrder::Intel) {
    return (start + length) <= (dlc * kBitsPerByte);  // LSB at start, MSB at start + length - 1
  }
  // Motorola: the MSB sits at bit (start % 8) of byte start / 8 and the bits run down to bit
  // 0, then on through the following bytes; the signal ends in byte start / 8 + bytes_after.
  const uint32_t bits_in_first_byte = (start % kBitsPerByte) + 1U;
  const uint32_t bytes_after =
      (length <= bits_in_first_byte) ? 0U : (((length - bits_in_first_byte) + kBitsPerByte - 1U) / kBitsPerByte);
  return ((start / kBitsPerByte) + bytes_after) < dlc;
}

uint32_t can_get_raw(const uint8_t* data, uint32_t dlc, const CanSignalDef& signal) {
  if ((data == nullptr) || !can_signal_fits(signal, dlc)) {
    return 0U;
  }
  const uint64_t word = load_word(data, dlc, signal.byte_order);
  return static_cast<uint32_t>((word >> lsb_index(signal)) & static_cast<uint64_t>(mask_of(signal.length_bits)));
}

void can_set_raw(uint8_t* data, uint32_t dlc, const CanSignalDef& signal, uint32_t raw) {
  if ((data == nullptr) || !can_signal_fits(signal, dlc)) {
    return;
  }
  const uint32_t shift = lsb_index(signal);
  const uint64_t mask = static_cast<uint64_t>(mask_of(signal.length_bits)) << shift;
  uint64_t word = load_word(data, dlc, signal.byte_order);
  word = (word & ~mask) | ((static_cast<uint64_t>(raw) << shift) & mask);
  store_word(data, dlc, signal.byte_order, word);
}

CanDecodedValue can_decode_signal(const uint8_t* data, uint32_t dlc, const CanSignalDef& signal) {
  if ((data == nullptr) || !can_signal_fits(signal, dlc)) {
    return CanDecodedValue{clamp(0.0F, signal.minimum, signal.maximum), false};
  }
  const float physical = (raw_to_float(can_get_raw(data, dlc, signal), signal) * signal.factor) + signal.offset;
  const bool in_range = (physical >= signal.minimum) && (physical <= signal.maximum);
  return CanDecodedValue{clamp(physical, signal.minimum, signal.maximum), in_range};
}

void can_encode_signal(uint8_t* data, uint32_t dlc, const CanSignalDef& signal, float physical) {
  const float fallback = clamp(0.0F, signal.minimum, signal.maximum);
  const float limited = clamp(finite_or(physical, fallback), signal.minimum, signal.maximum);
  const float factor = (signal.factor != 0.0F) ? signal.factor : 1.0F;
  const float steps = (limited - signal.offset) / factor;
  // Round half away from zero; the limits keep the value well inside int64.
  const int64_t rounded = static_cast<int64_t>((steps >= 0.0F) ? (steps + 0.5F) : (steps - 0.5F));
  const uint32_t length = signal.length_bits;
  if ((length == 0U) || (length > kCanMaxSignalBits)) {
    return;
  }
  int64_t raw_min = 0;
  int64_t raw_max = static_cast<int64_t>(mask_of(length));
  if (signal.is_signed) {
    raw_max = (static_cast<int64_t>(1) << (length - 1U)) - 1;
    raw_min = -raw_max - 1;
  }
  const int64_t bounded = (rounded < raw_min) ? raw_min : ((rounded > raw_max) ? raw_max : rounded);
  // Two's complement bits of the (possibly negative) raw value.
  const uint32_t bits = static_cast<uint32_t>(static_cast<uint64_t>(bounded) & static_cast<uint64_t>(mask_of(length)));
  can_set_raw(data, dlc, signal, bits);
}

}  // namespace tcu
}  // namespace amtcal
