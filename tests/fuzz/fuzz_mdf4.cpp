// libFuzzer target for the MDF4 reader (calib/src/formats/mdf4_reader.cpp): any byte sequence is
// either read or rejected with an Mdf4Error, never a crash, a hang or an unbounded allocation.
// Invariants checked (a violation traps): every error is one line naming the file; the decoded
// channels of a channel group have one value per record, as many as its decoded time master.
#include <cstddef>
#include <cstdint>
#include <string>

#include "amtcal/calib/formats/mdf4_reader.hpp"

using namespace amtcal::calib::mdf4;

namespace {

void check_message(const std::string& m) {
  if (m.find('\n') != std::string::npos || m.rfind("fuzz.mf4: ", 0) != 0) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const Measurement m = parse_mdf4(data, size, "fuzz.mf4");
    for (const ChannelGroup& g : m.groups) {
      if (!g.master.unsupported.empty()) check_message(g.master.unsupported);
      for (const Channel& c : g.channels) {
        if (!c.unsupported.empty()) {
          check_message(c.unsupported);
        } else if (g.master.unsupported.empty() && c.values.size() != g.master.values.size()) {
          __builtin_trap();
        }
      }
    }
  } catch (const Mdf4Error& e) {
    check_message(e.what());
  }
  return 0;
}
