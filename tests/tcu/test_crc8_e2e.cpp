// CRC-8 SAE J1850 against published check values, and the E2E profile 1 protect/check
// state machine (counter 0..14, delta rules, CRC over data ID + payload).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "amtcal/tcu/crc8_sae_j1850.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"

using namespace amtcal::tcu;

namespace {

// Independent bitwise CRC-8 (poly 0x1D, MSB first), written from the definition.
uint8_t bitwise_crc8(const uint8_t* d, uint32_t n, uint8_t init, uint8_t xorout) {
  uint32_t c = init;
  for (uint32_t i = 0; i < n; ++i) {
    c ^= d[i];
    for (int b = 0; b < 8; ++b) {
      c = (c & 0x80U) ? (((c << 1U) ^ 0x1DU) & 0xFFU) : ((c << 1U) & 0xFFU);
    }
  }
  return static_cast<uint8_t>(c ^ xorout);
}

constexpr E2eP01Config kCfg{0x1234U, 8U, 2U};

}  // namespace

TEST(Crc8SaeJ1850, CheckValue123456789) {
  const char* s = "123456789";
  EXPECT_EQ(crc8_sae_j1850(reinterpret_cast<const uint8_t*>(s), 9U), 0x4BU);  // CRC-8/SAE-J1850 catalogue
  // Profile 1 parameters (start 0x00, no final XOR) are CRC-8/GSM-A: check 0x37.
  EXPECT_EQ(crc8_j1850_update(0x00U, reinterpret_cast<const uint8_t*>(s), 9U), 0x37U);
}

TEST(Crc8SaeJ1850, AutosarCrcRoutineCheckValues) {
  // Check values of Crc_CalculateCRC8 in the AUTOSAR "Specification of CRC Routines".
  struct Case {
    uint8_t data[9];
    uint32_t n;
    uint8_t crc;
  };
  const Case cases[] = {
      {{0x00, 0x00, 0x00, 0x00}, 4, 0x59},
      {{0xF2, 0x01, 0x83}, 3, 0x37},
      {{0x0F, 0xAA, 0x00, 0x55}, 4, 0x79},
      {{0x00, 0xFF, 0x55, 0x11}, 4, 0xB8},
      {{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}, 9, 0xCB},
      {{0x92, 0x6B, 0x55}, 3, 0x8C},
      {{0xFF, 0xFF, 0xFF, 0xFF}, 4, 0x74},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(crc8_sae_j1850(c.data, c.n), c.crc);
  }
}

TEST(Crc8SaeJ1850, TableMatchesBitwiseDefinitionForEveryByte) {
  for (uint32_t b = 0; b < 256U; ++b) {
    const uint8_t d[2] = {static_cast<uint8_t>(b), static_cast<uint8_t>(255U - b)};
    EXPECT_EQ(crc8_sae_j1850(d, 2U), bitwise_crc8(d, 2U, 0xFF, 0xFF));
    EXPECT_EQ(crc8_j1850_update(0x00U, d, 2U), bitwise_crc8(d, 2U, 0x00, 0x00));
  }
}

TEST(E2eProfile1, CrcCoversDataIdLowHighThenPayloadWithoutCrcByte) {
  uint8_t frame[8] = {0xAA, 0x03, 0x10, 0x20, 0x30, 0x40, 0x50, 0x60};
  const uint8_t expected_input[9] = {0x34, 0x12, 0x03, 0x10, 0x20, 0x30, 0x40, 0x50, 0x60};
  EXPECT_EQ(e2e_p01_crc(0x1234U, frame, 8U), bitwise_crc8(expected_input, 9U, 0x00, 0x00));
  // The CRC byte itself is not covered.
  frame[0] = 0x55;
  EXPECT_EQ(e2e_p01_crc(0x1234U, frame, 8U), bitwise_crc8(expected_input, 9U, 0x00, 0x00));
}

TEST(E2eProfile1, ProtectWritesCounterNibbleAndCrcAndWrapsAt15) {
  E2eP01SenderState tx{};
  e2e_p01_sender_init(tx);
  for (uint32_t k = 0; k < 32U; ++k) {
    uint8_t frame[8] = {0, 0xF0, 1, 2, 3, 4, 5, 6};
    e2e_p01_protect(kCfg, tx, frame);
    EXPECT_EQ(frame[1] & 0x0FU, k % 15U) << "counter runs 0..14, never 15";
    EXPECT_EQ(frame[1] & 0xF0U, 0xF0U) << "upper nibble of byte 1 belongs to the payload";
    EXPECT_EQ(frame[0], e2e_p01_crc(kCfg.data_id, frame, 8U));
  }
}

namespace {
struct Link {
  E2eP01SenderState tx{};
  E2eP01ReceiverState rx{};
  uint8_t frame[8] = {};
  Link() {
    e2e_p01_sender_init(tx);
    e2e_p01_receiver_init(rx);
  }
  void send() {
    uint8_t f[8] = {0, 0, 9, 8, 7, 6, 5, 4};
    e2e_p01_protect(kCfg, tx, f);
    std::memcpy(frame, f, 8);
  }
  E2eP01Status check() { return e2e_p01_check(kCfg, rx, true, frame, 8U); }
};
}  // namespace

TEST(E2eProfile1, ReceiverStatusSequence) {
  // Table: action per cycle and the status E2E_P01Check must give (max delta init 2).
  Link l;
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::Initial);  // counter 0
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::Ok);        // 1
  EXPECT_EQ(l.check(), E2eP01Status::Repeated);  // 1 again
  l.send();
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::OkSomeLost);  // 3: one frame (2) lost
  EXPECT_EQ(l.rx.lost_data, 1U);
  l.send();
  l.send();
  l.send();
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::WrongSequence);  // 7: jump of 4 > 2 + 1
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::Ok);  // 8: resynchronized on 7
  EXPECT_EQ(e2e_p01_check(kCfg, l.rx, false, nullptr, 0U), E2eP01Status::NoNewData);
  l.send();
  l.send();
  l.send();
  // Each check call widens the accepted jump by one: after the NoNewData call 8 -> 11 is
  // delta 3 <= 2 + 2.
  EXPECT_EQ(l.check(), E2eP01Status::OkSomeLost);
  l.send();
  l.frame[4] ^= 0x01U;  // corrupted payload bit
  EXPECT_EQ(l.check(), E2eP01Status::WrongCrc);
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::OkSomeLost);  // 13 after 11: the corrupted 12 counts as lost
}

TEST(E2eProfile1, MaxDeltaCounterInitMeaning) {
  // AUTOSAR: with MaxDeltaCounterInit = 2, right after a valid frame the next reception
  // accepts counter jumps 1, 2 and 3, but not 4.
  for (uint32_t jump = 1; jump <= 5; ++jump) {
    Link l;
    l.send();
    ASSERT_EQ(l.check(), E2eP01Status::Initial);
    for (uint32_t k = 0; k < jump; ++k) {
      l.send();
    }
    const E2eP01Status s = l.check();
    if (jump == 1U) {
      EXPECT_EQ(s, E2eP01Status::Ok);
    } else if (jump <= 3U) {
      EXPECT_EQ(s, E2eP01Status::OkSomeLost) << jump;
      EXPECT_EQ(l.rx.lost_data, jump - 1U);
    } else {
      EXPECT_EQ(s, E2eP01Status::WrongSequence) << jump;
    }
  }
}

TEST(E2eProfile1, CounterWrapFrom14To0IsInSequence) {
  Link l;
  l.send();
  EXPECT_EQ(l.check(), E2eP01Status::Initial);
  for (int k = 1; k < 40; ++k) {
    l.send();
    EXPECT_EQ(l.check(), E2eP01Status::Ok) << "frame " << k;
  }
}

TEST(E2eProfile1, MalformedFramesAreErrors) {
  Link l;
  l.send();
  EXPECT_EQ(e2e_p01_check(kCfg, l.rx, true, l.frame, 7U), E2eP01Status::WrongCrc);  // wrong DLC
  // Counter 15 with a matching CRC is still an error: profile 1 never sends 15.
  l.frame[1] = static_cast<uint8_t>((l.frame[1] & 0xF0U) | 0x0FU);
  l.frame[0] = e2e_p01_crc(kCfg.data_id, l.frame, 8U);
  EXPECT_EQ(l.check(), E2eP01Status::WrongCrc);
  // A frame of another data ID (same payload) fails the CRC.
  const E2eP01Config other{0x1235U, 8U, 2U};
  E2eP01SenderState tx{};
  e2e_p01_sender_init(tx);
  uint8_t f[8] = {0, 0, 9, 8, 7, 6, 5, 4};
  e2e_p01_protect(other, tx, f);
  EXPECT_EQ(e2e_p01_check(kCfg, l.rx, true, f, 8U), E2eP01Status::WrongCrc);
}
