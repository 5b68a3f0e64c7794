// The calibration struct and its range table: defaults valid, chromosome lengths of Table 3.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "amtcal/tcu/actuator_calibration_ranges.hpp"

using namespace amtcal::tcu;

TEST(ActuatorCalibration, DefaultsAreWithinTheirRanges) {
  const ActuatorCalibration cal = default_actuator_calibration();
  for (const ActuatorParamRange& r : kActuatorParamRanges) {
    const float v = *actuator_param_slot(cal, r.id);
    EXPECT_GE(v, r.min) << r.name;
    EXPECT_LE(v, r.max) << r.name;
    EXPECT_GT(r.precision, 0.0F) << r.name;
    EXPECT_LT(r.min, r.max) << r.name;
    EXPECT_GT(std::strlen(r.unit), 0U) << r.name;
  }
  EXPECT_TRUE(actuator_calibration_valid(cal));
}

TEST(ActuatorCalibration, TableFollowsEnumOrderAndEverySlotIsDistinct) {
  ActuatorCalibration cal = default_actuator_calibration();
  std::set<const float*> slots;
  for (uint32_t i = 0U; i < kActuatorParamCount; ++i) {
    EXPECT_EQ(static_cast<uint32_t>(kActuatorParamRanges[i].id), i);
    slots.insert(actuator_param_slot(cal, kActuatorParamRanges[i].id));
  }
  EXPECT_EQ(slots.size(), kActuatorParamCount);
  // Writing through a slot changes exactly the named field.
  *actuator_param_slot(cal, ActuatorParamId::FsmpcC1) = 77.0F;
  EXPECT_FLOAT_EQ(cal.asmc.fsmpc.c1_per_s, 77.0F);
  *actuator_param_slot(cal, ActuatorParamId::PcvDitherAmplitude) = 0.07F;
  EXPECT_FLOAT_EQ(cal.pcv_current.dither_amplitude_A, 0.07F);
}

TEST(ActuatorCalibration, SmcChromosomesAre49BitsAtPrecision01) {
  // Table 3.2: c1, c2, lambda, W at precision 0.1 -> 49 bits for FSMPC, SMPC and SMSC.
  for (const auto* chromosome : {kFsmpcChromosome, kSmpcChromosome, kSmscChromosome}) {
    uint32_t bits = 0U;
    for (uint32_t k = 0U; k < 4U; ++k) {
      const ActuatorParamRange& r = kActuatorParamRanges[static_cast<uint32_t>(chromosome[k])];
      EXPECT_FLOAT_EQ(r.precision, 0.1F) << r.name;
      bits += ga_bit_length(r);
    }
    EXPECT_EQ(bits, 49U);
  }
  // Eq. 3.18's worked example: [0, 5] at 0.1 -> 6 bits.
  EXPECT_EQ(ga_bit_length(0.0F, 5.0F, 0.1F), 6U);
  EXPECT_EQ(kFuzzyRuleBits, 294U);
}

TEST(ActuatorCalibration, OutOfRangeOrNonFiniteValuesAreInvalid) {
  ActuatorCalibration cal = default_actuator_calibration();
  cal.asmc.fsmpc.c1_per_s = 401.0F;
  EXPECT_FALSE(actuator_calibration_valid(cal));
  cal = default_actuator_calibration();
  cal.pcv_current.kp_V_A = std::nanf("");
  EXPECT_FALSE(actuator_calibration_valid(cal));
  cal = default_actuator_calibration();
  cal.asmc.fuzzy.rules.dw_code[2][5] = 9U;
  EXPECT_FALSE(actuator_calibration_valid(cal));
}
