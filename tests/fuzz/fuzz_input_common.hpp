// Shared by the host-reader libFuzzer targets: a reader of untrusted text either returns a
// value or throws InputError (the one way bad input is reported, README "Exit codes"); any
// other exception escapes to libFuzzer, which reports it as a crash, like a sanitizer finding.
#ifndef AMTCAL_TESTS_FUZZ_INPUT_COMMON_HPP
#define AMTCAL_TESTS_FUZZ_INPUT_COMMON_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include "amtcal/calib/formats/input_error.hpp"

namespace amtcal::fuzz {

/// Traps (a libFuzzer crash) unless ok: the invariants a target checks on accepted input.
inline void check(bool ok) {
  if (!ok) __builtin_trap();
}

/// Runs read(text); an InputError is the expected answer to bad input and must name the file.
template <class Read>
void read_untrusted(const uint8_t* data, size_t size, const std::string& name, Read read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text, name);
  } catch (const amtcal::calib::InputError& e) {
    check(e.file() == name);
  }
}

}  // namespace amtcal::fuzz

#endif  // AMTCAL_TESTS_FUZZ_INPUT_COMMON_HPP
