// Bit layout of Intel and Motorola signals against bytes worked out by hand from the DBC
// conventions, and the encode -> decode round trip of every signal of the bus at its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_signal_codec.hpp"

using namespace amtcal::tcu;

namespace {
const CanMessageDef& message_of(uint32_t signal_index) {
  for (const CanMessageDef& m : kCanMessages) {
    if (signal_index >= m.first_signal && signal_index < static_cast<uint32_t>(m.first_signal + m.signal_count)) {
      return m;
    }
  }
  ADD_FAILURE() << "signal " << signal_index << " belongs to no message";
  return kCanMessages[0];
}
}  // namespace

TEST(CanSignalCodec, MotorolaSixteenBitsAtStartBit23AreBytes2And3BigEndian) {
  // Motorola, start bit 23 = MSB in byte 2 bit 7; LSB lands in byte 3 bit 0.
  const CanSignalDef s{"m", 23U, 16U, CanByteOrder::Motorola, false, 1.0F, 0.0F, 0.0F, 65535.0F};
  uint8_t d[8] = {};
  can_set_raw(d, 8U, s, 0x1234U);
  EXPECT_EQ(d[2], 0x12U);
  EXPECT_EQ(d[3], 0x34U);
  EXPECT_EQ(d[1], 0U);
  EXPECT_EQ(d[4], 0U);
  EXPECT_EQ(can_get_raw(d, 8U, s), 0x1234U);
}

TEST(CanSignalCodec, MotorolaCrossingBytesMidNibble) {
  // 12 bits, MSB at bit 11 (byte 1 bit 3): bits 11..8 of byte 1, then byte 2 bits 7..0.
  const CanSignalDef s{"m", 11U, 12U, CanByteOrder::Motorola, false, 1.0F, 0.0F, 0.0F, 4095.0F};
  uint8_t d[8] = {0, 0xF0, 0, 0, 0, 0, 0, 0};
  can_set_raw(d, 8U, s, 0xABCU);
  EXPECT_EQ(d[1], 0xFAU);  // upper nibble untouched
  EXPECT_EQ(d[2], 0xBCU);
  EXPECT_EQ(can_get_raw(d, 8U, s), 0xABCU);
}

TEST(CanSignalCodec, IntelTwelveBitsAtStartBit28) {
  // Intel, LSB at bit 28 (byte 3 bit 4): low nibble of the value in the high nibble of
  // byte 3, the rest in byte 4.
  const CanSignalDef s{"i", 28U, 12U, CanByteOrder::Intel, false, 1.0F, 0.0F, 0.0F, 4095.0F};
  uint8_t d[8] = {0, 0, 0, 0x0F, 0, 0, 0, 0};
  can_set_raw(d, 8U, s, 0xABCU);
  EXPECT_EQ(d[3], 0xCFU);
  EXPECT_EQ(d[4], 0xABU);
  EXPECT_EQ(can_get_raw(d, 8U, s), 0xABCU);
}

TEST(CanSignalCodec, SignedScaledValuesAndRounding) {
  const CanSignalDef& torque = can_signal(CanSignal::TorqueRequest);  // Intel 16 bit signed, 0.1 Nm
  uint8_t d[8] = {};
  can_encode_signal(d, 8U, torque, -123.44F);
  EXPECT_EQ(can_get_raw(d, 8U, torque), static_cast<uint32_t>(65536 - 1234));  // two's complement of -1234
  EXPECT_NEAR(can_decode_signal(d, 8U, torque).value, -123.4F, 1e-3F);
  can_encode_signal(d, 8U, torque, 0.06F);  // rounds to 1 step
  EXPECT_EQ(can_get_raw(d, 8U, torque), 1U);
}

TEST(CanSignalCodec, EverySignalRoundTripsAtItsLimitsAndClampsBeyond) {
  for (uint32_t i = 0; i < kCanSignalCount; ++i) {
    const CanSignalDef& s = kCanSignals[i];
    const CanMessageDef& m = message_of(i);
    SCOPED_TRACE(s.name);
    ASSERT_TRUE(can_signal_fits(s, m.dlc));
    const float step = s.factor;
    const float mid = s.minimum + std::round((s.maximum - s.minimum) / (2.0F * step)) * step;
    const float values[] = {s.minimum, s.maximum, mid};
    for (const float v : values) {
      uint8_t d[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
      can_encode_signal(d, m.dlc, s, v);
      const CanDecodedValue back = can_decode_signal(d, m.dlc, s);
      EXPECT_TRUE(back.in_range);
      EXPECT_NEAR(back.value, v, 0.5F * step) << "value " << v;
    }
    // Out of range: clamped to the limits on encoding.
    uint8_t d[8] = {};
    can_encode_signal(d, m.dlc, s, s.maximum + 100.0F * step + 1000.0F);
    EXPECT_NEAR(can_decode_signal(d, m.dlc, s).value, s.maximum, 0.5F * step);
    can_encode_signal(d, m.dlc, s, s.minimum - 100.0F * step - 1000.0F);
    EXPECT_NEAR(can_decode_signal(d, m.dlc, s).value, s.minimum, 0.5F * step);
    // Non-finite: the value of the range nearest zero.
    can_encode_signal(d, m.dlc, s, std::numeric_limits<float>::quiet_NaN());
    const float nearest_zero = (s.minimum > 0.0F) ? s.minimum : ((s.maximum < 0.0F) ? s.maximum : 0.0F);
    EXPECT_NEAR(can_decode_signal(d, m.dlc, s).value, nearest_zero, 0.5F * step);
  }
}

TEST(CanSignalCodec, SignalsOfAMessageDoNotOverlap) {
  // Encoding one signal at its maximum must leave every other signal of the message at 0.
  for (const CanMessageDef& m : kCanMessages) {
    for (uint32_t a = 0; a < m.signal_count; ++a) {
      uint8_t d[8] = {};
      const CanSignalDef& sa = kCanSignals[m.first_signal + a];
      can_set_raw(d, m.dlc, sa, 0xFFFFFFFFU);
      for (uint32_t b = 0; b < m.signal_count; ++b) {
        if (b != a) {
          EXPECT_EQ(can_get_raw(d, m.dlc, kCanSignals[m.first_signal + b]), 0U)
              << sa.name << " overlaps " << kCanSignals[m.first_signal + b].name;
        }
      }
    }
  }
}

TEST(CanSignalCodec, RawBeyondPhysicalRangeDecodesAsOutOfRange) {
  const CanSignalDef& speed = can_signal(CanSignal::EngineSpeed);  // 0..8000 rpm in 0.25 steps
  uint8_t d[8] = {};
  can_set_raw(d, 8U, speed, 0xFFFFU);  // 16383.75 rpm: a "signal not available" pattern
  const CanDecodedValue v = can_decode_signal(d, 8U, speed);
  EXPECT_FALSE(v.in_range);
  EXPECT_FLOAT_EQ(v.value, 8000.0F);
}

TEST(CanSignalCodec, SignalOutsideTheFrameIsNeverTouched) {
  const CanSignalDef s{"x", 60U, 8U, CanByteOrder::Intel, false, 1.0F, 0.0F, 0.0F, 255.0F};
  uint8_t d[8] = {};
  EXPECT_FALSE(can_signal_fits(s, 8U));
  can_set_raw(d, 8U, s, 0xFFU);
  for (const uint8_t b : d) {
    EXPECT_EQ(b, 0U);
  }
  EXPECT_EQ(can_get_raw(d, 8U, s), 0U);
  EXPECT_FALSE(can_decode_signal(d, 8U, s).in_range);
}

TEST(CanSignalCodec, FitsMatchesABitByBitWalkForEveryLayout) {
  // Reference: walk the signal's bits as the DBC numbering defines them.
  auto walk_fits = [](uint32_t start, uint32_t length, bool motorola, uint32_t dlc) {
    uint32_t pos = start;
    for (uint32_t i = 0; i < length; ++i) {
      if (pos >= dlc * 8U) {
        return false;
      }
      pos = motorola ? ((pos % 8U == 0U) ? pos + 15U : pos - 1U) : pos + 1U;
    }
    return length > 0U;
  };
  for (uint32_t dlc = 0; dlc <= 8U; ++dlc) {
    for (uint32_t start = 0; start < 64U; ++start) {
      for (uint32_t length = 1; length <= 32U; ++length) {
        for (const bool motorola : {false, true}) {
          const CanSignalDef s{"x",
                               static_cast<uint8_t>(start),
                               static_cast<uint8_t>(length),
                               motorola ? CanByteOrder::Motorola : CanByteOrder::Intel,
                               false,
                               1.0F,
                               0.0F,
                               0.0F,
                               1.0F};
          ASSERT_EQ(can_signal_fits(s, dlc), walk_fits(start, length, motorola, dlc))
              << "dlc " << dlc << " start " << start << " length " << length << " motorola " << motorola;
        }
      }
    }
  }
}
