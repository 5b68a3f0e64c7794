// libFuzzer target: the trajectory map CSV reader (docs/MAP_FORMAT.md). Accepted input must
// survive format -> parse with the same shape and cells.
#include "amtcal/calib/formats/map_csv.hpp"
#include "fuzz_input_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace amtcal::calib;
  amtcal::fuzz::read_untrusted(data, size, "fuzz.csv", [](const std::string& text, const std::string& name) {
    const TrajectoryMapFile m = parse_map_csv(text, name);
    const TrajectoryMapFile again = parse_map_csv(format_map_csv(m), name);
    amtcal::fuzz::check(again.cells.size() == m.cells.size() && again.x_count() == m.x_count() &&
                        again.y_count() == m.y_count() && again.kind == m.kind);
    for (std::size_t i = 0; i < m.cells.size(); ++i) {
      amtcal::fuzz::check(again.cells[i].t1_ms == m.cells[i].t1_ms && again.cells[i].t2_ms == m.cells[i].t2_ms &&
                          again.cells[i].t3_ms == m.cells[i].t3_ms);
    }
  });
  return 0;
}
