// 64-bit FNV-1a of a text: a fingerprint that is the same on every platform and standard
// library (std::hash is not), for config and calibration fingerprints and per-point seeds.
#ifndef AMTCAL_CALIB_FNV1A_HPP
#define AMTCAL_CALIB_FNV1A_HPP

#include <cstdint>
#include <string_view>

namespace amtcal::calib {

inline std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001B3ULL;  // FNV prime
  }
  return h;
}

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_FNV1A_HPP
