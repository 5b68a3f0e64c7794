// libFuzzer target: the actuator calibration CSV reader (amtcal-sil --calibration, the jobs'
// [controller] calibration key). Accepted input must survive format -> parse unchanged.
#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "fuzz_input_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace amtcal::calib;
  amtcal::fuzz::read_untrusted(data, size, "fuzz.csv", [](const std::string& text, const std::string& name) {
    const ActuatorCalibrationFile f = parse_actuator_calibration_csv(text, name);
    const ActuatorCalibrationFile again = parse_actuator_calibration_csv(format_actuator_calibration_csv(f), name);
    amtcal::fuzz::check(same_calibration(f.calibration, again.calibration));
  });
  return 0;
}
