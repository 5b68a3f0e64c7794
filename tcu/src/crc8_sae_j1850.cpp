#include "amtcal/tcu/crc8_sae_j1850.hpp"

namespace amtcal {
namespace tcu {
namespace {

// 256-entry table built at compile time from the polynomial (flash, not RAM).
struct Crc8Table {
  uint8_t value[256];
};

constexpr Crc8Table make_table() {
  Crc8Table t{};
  for (uint32_t i = 0U; i < 256U; ++i) {
    uint8_t crc = static_cast<uint8_t>(i);
    for (uint32_t bit = 0U; bit < 8U; ++bit) {
      const bool msb = (crc & 0x80U) != 0U;
      crc = static_cast<uint8_t>(crc << 1U);
      if (msb) {
        crc = static_cast<uint8_t>(crc ^ kCrc8J1850Polynomial);
      }
    }
    t.value[i] = crc;
  }
  return t;
}

constexpr Crc8Table kTable = make_table();

}  // namespace

uint8_t crc8_j1850_update(uint8_t crc, const uint8_t* data, uint32_t length) {
  uint8_t c = crc;
  if (data == nullptr) {
    return c;
  }
  for (uint32_t i = 0U; i < length; ++i) {
    c = kTable.value[static_cast<uint8_t>(c ^ data[i])];
  }
  return c;
}

uint8_t crc8_sae_j1850(const uint8_t* data, uint32_t length) {
  return static_cast<uint8_t>(crc8_j1850_update(kCrc8J1850StartValue, data, length) ^ kCrc8J1850XorValue);
}

}  // namespace tcu
}  // namespace amtcal
