#include "amtcal/tcu/actuator_calibration_ranges.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

bool actuator_constraint_holds(const ActuatorCalibration& cal, const ActuatorConstraint& constraint) {
  if ((constraint.field >= kActuatorFieldCount) || (constraint.other >= kActuatorFieldCount)) {
    return false;
  }
  const ActuatorField& a = kActuatorFields[constraint.field];
  const ActuatorField& b = kActuatorFields[constraint.other];
  if ((a.type != CalibrationValueType::Float32) || (b.type != CalibrationValueType::Float32)) {
    return false;
  }
  const float v = a.float_access.get_const(cal);
  const float w = b.float_access.get_const(cal);
  bool holds = false;
  switch (constraint.relation) {
    case ValueRelation::Above:
      holds = v > w;
      break;
    case ValueRelation::Below:
      holds = v < w;
      break;
    case ValueRelation::NotAbove:
      holds = v <= w;
      break;
  }
  return holds;
}

bool actuator_calibration_valid(const ActuatorCalibration& cal) {
  bool ok = true;
  for (uint32_t i = 0U; i < kActuatorFieldCount; ++i) {
    const ActuatorField& f = kActuatorFields[i];
    if (f.type == CalibrationValueType::Float32) {
      const float v = f.float_access.get_const(cal);
      ok = ok && is_finite(v) && (v >= f.min) && (v <= f.max);
    } else {
      const float v = f.bool_access.get_const(cal) ? 1.0F : 0.0F;
      ok = ok && (v >= f.min) && (v <= f.max);
    }
  }
  for (uint32_t k = 0U; k < kActuatorConstraintCount; ++k) {
    ok = ok && actuator_constraint_holds(cal, kActuatorConstraints[k]);
  }
  for (uint32_t row = 0U; row < kFuzzyInputSets; ++row) {
    for (uint32_t col = 0U; col < kFuzzyInputSets; ++col) {
      ok = ok && (cal.asmc.fuzzy.rules.dw_code[row][col] < kFuzzyOutputSets) &&
           (cal.asmc.fuzzy.rules.dlambda_code[row][col] < kFuzzyOutputSets);
    }
  }
  return ok;
}

}  // namespace tcu
}  // namespace amtcal
