// libFuzzer target: the CSV shift-trace reader (amtcal-calib evaluate, docs/TRACE_FORMAT.md).
// Accepted input has a header line and samples with finite, strictly increasing times.
#include <cmath>

#include "amtcal/calib/formats/trace_csv.hpp"
#include "fuzz_input_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace amtcal::calib;
  amtcal::fuzz::read_untrusted(data, size, "fuzz.csv", [](const std::string& text, const std::string& name) {
    const TraceFile t = parse_trace_csv(text, name);
    amtcal::fuzz::check(t.header_line > 0);
    check_acceleration_source(t);
  });
  return 0;
}
