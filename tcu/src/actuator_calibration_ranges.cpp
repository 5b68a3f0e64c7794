#include "amtcal/tcu/actuator_calibration_ranges.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

bool actuator_calibration_valid(const ActuatorCalibration& cal) {
  bool ok = true;
  for (uint32_t i = 0U; i < kActuatorParamCount; ++i) {
    const ActuatorParamRange& r = kActuatorParamRanges[i];
    const float v = *actuator_param_slot(cal, r.id);
    ok = ok && is_finite(v) && (v >= r.min) && (v <= r.max);
  }
  for (uint32_t k = 1U; k < kFuzzyOutputSets; ++k) {
    ok = ok && (cal.asmc.fuzzy.output_centre[k] > cal.asmc.fuzzy.output_centre[k - 1U]);
  }
  for (uint32_t row = 0U; row < kFuzzyInputSets; ++row) {
    for (uint32_t col = 0U; col < kFuzzyInputSets; ++col) {
      ok = ok && (cal.asmc.fuzzy.rules.dw_code[row][col] < kFuzzyOutputSets) &&
           (cal.asmc.fuzzy.rules.dlambda_code[row][col] < kFuzzyOutputSets);
    }
  }
  ok = ok && (cal.clutch.min_current_A <= cal.clutch.max_current_A);
  return ok;
}

}  // namespace tcu
}  // namespace amtcal
