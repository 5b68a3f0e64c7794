// CRC-8 with the SAE J1850 polynomial 0x1D (x^8 + x^4 + x^3 + x^2 + 1), MSB first, no
// reflection. Two parameter sets use it:
//  * plain CRC-8/SAE-J1850 (AUTOSAR Crc_CalculateCRC8): start 0xFF, final XOR 0xFF,
//    check value "123456789" -> 0x4B;
//  * AUTOSAR E2E profile 1: start 0x00, final XOR 0x00 (CRC-8/GSM-A parameters),
//    check value "123456789" -> 0x37 (see docs/CAN.md).
// The update function is chainable, so a CRC can run over the data ID and then the payload.
#ifndef AMTCAL_TCU_CRC8_SAE_J1850_HPP
#define AMTCAL_TCU_CRC8_SAE_J1850_HPP

#include <cstdint>

namespace amtcal {
namespace tcu {

constexpr uint8_t kCrc8J1850Polynomial = 0x1DU;
constexpr uint8_t kCrc8J1850StartValue = 0xFFU;
constexpr uint8_t kCrc8J1850XorValue = 0xFFU;

/// Raw CRC register update over length bytes (no start value or final XOR applied).
/// Bounded: one table look-up per byte.
uint8_t crc8_j1850_update(uint8_t crc, const uint8_t* data, uint32_t length);

/// Plain CRC-8/SAE-J1850: start 0xFF, final XOR 0xFF.
uint8_t crc8_sae_j1850(const uint8_t* data, uint32_t length);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CRC8_SAE_J1850_HPP
