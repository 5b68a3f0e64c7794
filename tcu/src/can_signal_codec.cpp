#include "amtcal/tcu/can_signal_codec.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint32_t kBitsPerByte = 8U;

/// Bit position (0..63, byte * 8 + bit-in-byte) of the signal's bit number i, counted from
/// the LSB for Intel and from the MSB for Motorola. Returns 64 when it leaves the frame.
uint32_t next_position(uint32_t position, CanByteOrder order) {
  if (order == CanByteOrder::Intel) {
    return position + 1U;
  }
  // Motorola: walk towards bit 0 of the byte, then continue at bit 7 of the next byte.
  return ((position % kBitsPerByte) == 0U) ? (position + 15U) : (position - 1U);
}

uint32_t mask_of(uint32_t length_bits) {
  return (length_bits >= 32U) ? 0xFFFFFFFFU : ((1U << length_bits) - 1U);
}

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
  if ((length == 0U) || (length > kCanMaxSignalBits) || (dlc > kCanMaxDlc)) {
    return false;
  }
  const uint32_t frame_bits = dlc * kBitsPerByte;
  uint32_t position = signal.start_bit;
  for (uint32_t i = 0U; i < length; ++i) {
    if (position >= frame_bits) {
      return false;
    }
    position = next_position(position, signal.byte_order);
  }
  return true;
}

uint32_t can_get_raw(const uint8_t* data, uint32_t dlc, const CanSignalDef& signal) {
  if ((data == nullptr) || !can_signal_fits(signal, dlc)) {
    return 0U;
  }
  const uint32_t length = signal.length_bits;
  uint32_t raw = 0U;
  uint32_t position = signal.start_bit;
  for (uint32_t i = 0U; i < length; ++i) {
    const uint32_t bit = (static_cast<uint32_t>(data[position / kBitsPerByte]) >> (position % kBitsPerByte)) & 1U;
    // Intel: bit i is raw bit i. Motorola: bit i is raw bit (length - 1 - i).
    const uint32_t raw_bit = (signal.byte_order == CanByteOrder::Intel) ? i : (length - 1U - i);
    raw |= bit << raw_bit;
    position = next_position(position, signal.byte_order);
  }
  return raw;
}

void can_set_raw(uint8_t* data, uint32_t dlc, const CanSignalDef& signal, uint32_t raw) {
  if ((data == nullptr) || !can_signal_fits(signal, dlc)) {
    return;
  }
  const uint32_t length = signal.length_bits;
  uint32_t position = signal.start_bit;
  for (uint32_t i = 0U; i < length; ++i) {
    const uint32_t raw_bit = (signal.byte_order == CanByteOrder::Intel) ? i : (length - 1U - i);
    const uint32_t bit = (raw >> raw_bit) & 1U;
    const uint32_t byte_index = position / kBitsPerByte;
    const uint8_t bit_mask = static_cast<uint8_t>(1U << (position % kBitsPerByte));
    if (bit != 0U) {
      data[byte_index] = static_cast<uint8_t>(data[byte_index] | bit_mask);
    } else {
      data[byte_index] = static_cast<uint8_t>(data[byte_index] & static_cast<uint8_t>(~bit_mask));
    }
    position = next_position(position, signal.byte_order);
  }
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
