// Allowed range, unit and resolution of every field of ActuatorCalibration, as constexpr tables
// the GA, the map generator, the calibration-file reader and actuator_calibration_valid() use.
// The tables are generated from tcu/calibration/schema.toml (cmake/generators/amtcal_schemagen.py,
// docs/CALIBRATION_PARAMETERS.md): kActuatorParamRanges holds the GA-tunable floats
// (ActuatorParamId), kActuatorFields every row of the calibration file (those floats, the
// super-twisting form fields and the flags), kActuatorConstraints the rules between two rows. The
// fuzzy rule base is coded separately (fuzzy_rules_encode, 294 bits).
#ifndef AMTCAL_TCU_ACTUATOR_CALIBRATION_RANGES_HPP
#define AMTCAL_TCU_ACTUATOR_CALIBRATION_RANGES_HPP

#include <cstdint>

#include "amtcal/tcu/actuator_calibration.hpp"

namespace amtcal {
namespace tcu {

enum class ActuatorParamId : uint8_t;  // generated, below

struct ActuatorParamRange {
  const char* name;  ///< path in ActuatorCalibration
  const char* unit;
  float min;
  float max;
  float precision;  ///< GA / map resolution (eq. 3.18 epsilon)
  ActuatorParamId id;
};

enum class CalibrationValueType : uint8_t { Float32 = 0U, Bool = 1U };

/// A field of ActuatorCalibration through generated accessor functions: the mutable one for
/// host tools that write a calibration, the const one for readers (the TCU only reads).
struct ActuatorFloatAccess {
  float& (*get)(ActuatorCalibration& cal);
  const float& (*get_const)(const ActuatorCalibration& cal);
};
struct ActuatorBoolAccess {
  bool& (*get)(ActuatorCalibration& cal);
  const bool& (*get_const)(const ActuatorCalibration& cal);
};

/// One row of the calibration file. Booleans have min 0, max 1 unless the schema restricts them.
struct ActuatorField {
  const char* name;  ///< path in ActuatorCalibration = parameter name in the calibration file
  const char* unit;  ///< "bool" for the flags
  float min;
  float max;
  float resolution;
  CalibrationValueType type;
  ActuatorFloatAccess float_access;  ///< null for booleans
  ActuatorBoolAccess bool_access;    ///< null for floats
};

enum class ValueRelation : uint8_t {
  Above = 0U,     ///< value > other
  Below = 1U,     ///< value < other
  NotAbove = 2U,  ///< value <= other
};

/// A rule between two float rows of kActuatorFields, reported at `field`.
struct ActuatorConstraint {
  uint32_t field;
  ValueRelation relation;
  uint32_t other;
  const char* message;
};

}  // namespace tcu
}  // namespace amtcal

// ActuatorParamId, kActuatorParamCount, kActuatorParamRanges, kActuatorParamAccess,
// kActuatorFieldCount, kActuatorFields, kActuatorConstraints (generated into the build tree).
#include "amtcal/tcu/schema/actuator_calibration_table.hpp"

namespace amtcal {
namespace tcu {

/// The float of cal that id names (host tools write through it, the TCU only reads).
constexpr float* actuator_param_slot(ActuatorCalibration& cal, ActuatorParamId id) {
  const uint32_t i = static_cast<uint32_t>(id);
  return &kActuatorParamAccess[(i < kActuatorParamCount) ? i : 0U].get(cal);
}
constexpr const float* actuator_param_slot(const ActuatorCalibration& cal, ActuatorParamId id) {
  const uint32_t i = static_cast<uint32_t>(id);
  return &kActuatorParamAccess[(i < kActuatorParamCount) ? i : 0U].get_const(cal);
}

/// Bits of one parameter in the GA chromosome, eq. 3.18: ceil(log2((max - min)/eps + 1)).
constexpr uint32_t ga_bit_length(float min, float max, float precision) {
  const float levels = ((max - min) / precision) + 1.0F;
  uint32_t bits = 0U;
  float capacity = 1.0F;
  while ((bits < 32U) && (capacity < (levels - 0.001F))) {  // bounded: at most 32 iterations
    capacity *= 2.0F;
    ++bits;
  }
  return bits;
}

constexpr uint32_t ga_bit_length(const ActuatorParamRange& r) { return ga_bit_length(r.min, r.max, r.precision); }

/// The SMC chromosomes of Table 3.2: (c1, c2, lambda, W) of FSMPC, SMPC and SMSC, 49 bits each.
constexpr ActuatorParamId kFsmpcChromosome[4] = {ActuatorParamId::FsmpcC1, ActuatorParamId::FsmpcC2,
                                                 ActuatorParamId::FsmpcLambda, ActuatorParamId::FsmpcW};
constexpr ActuatorParamId kSmpcChromosome[4] = {ActuatorParamId::SmpcC1, ActuatorParamId::SmpcC2,
                                                ActuatorParamId::SmpcLambda, ActuatorParamId::SmpcW};
constexpr ActuatorParamId kSmscChromosome[4] = {ActuatorParamId::SmscC1, ActuatorParamId::SmscC2,
                                                ActuatorParamId::SmscLambda, ActuatorParamId::SmscW};

/// True when the constraint holds for cal (false for an index outside kActuatorFields or a
/// boolean row).
bool actuator_constraint_holds(const ActuatorCalibration& cal, const ActuatorConstraint& constraint);

/// Every field of kActuatorFields finite and within [min, max] (floats, law form fields and
/// flags), every kActuatorConstraints rule, every rule code 0..7.
bool actuator_calibration_valid(const ActuatorCalibration& cal);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_ACTUATOR_CALIBRATION_RANGES_HPP
