// Fuzzy tuner (§3.2.2): centre of gravity (eq. 3.16) against hand-computed values, the
// 294-bit GA coding, symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "amtcal/tcu/actuator_calibration.hpp"
#include "amtcal/tcu/fuzzy_tuner.hpp"

namespace {
using namespace amtcal::tcu;

FuzzyTunerParams params_with_all(uint8_t code) {
  FuzzyTunerParams p = default_actuator_calibration().asmc.fuzzy;
  p.output_half_width = 1.0F;
  const float centres[8] = {-3.0F, -2.0F, -1.0F, -0.25F, 0.25F, 1.0F, 2.0F, 3.0F};
  for (uint32_t k = 0U; k < 8U; ++k) {
    p.output_centre[k] = centres[k];
  }
  for (uint32_t i = 0U; i < 7U; ++i) {
    for (uint32_t j = 0U; j < 7U; ++j) {
      p.rules.dw_code[i][j] = code;
      p.rules.dlambda_code[i][j] = code;
    }
  }
  return p;
}

// Sets: index 0 = NB (-3) ... 3 = ZO (0) ... 6 = PB (3). Areas with min implication and
// half-width 1: A(h) = h (2 - h).
}  // namespace

TEST(FuzzyTuner, CogOfTwoRulesWithEqualStrength) {
  FuzzyTunerParams p = params_with_all(kFuzzyNZ);
  p.rules.dw_code[3][3] = kFuzzyPB;  // (s ZO, s' ZO) -> PB, centre 3
  p.rules.dw_code[4][3] = kFuzzyNS;  // (s PS, s' ZO) -> NS, centre -1
  // s = 0.5: ZO 0.5, PS 0.5; s' = 0: ZO 1 -> strengths 0.5, 0.5, equal areas -> (3 - 1) / 2.
  EXPECT_NEAR(fuzzy_infer(p, 0.5F, 0.0F).y_dw, 1.0F, 1e-6F);
}

TEST(FuzzyTuner, CogUsesClippedAreasNotStrengths) {
  FuzzyTunerParams p = params_with_all(kFuzzyNZ);
  p.rules.dw_code[3][3] = kFuzzyPB;
  p.rules.dw_code[4][3] = kFuzzyNB;
  // s = 0.25: h = 0.75 (PB) and 0.25 (NB); A = 0.9375 and 0.4375;
  // y = (3 * 0.9375 - 3 * 0.4375) / 1.375 = 1.0909 (a strength-weighted mean would give 1.5).
  EXPECT_NEAR(fuzzy_infer(p, 0.25F, 0.0F).y_dw, 1.5F / 1.375F, 1e-5F);
}

TEST(FuzzyTuner, CogOfFourRules) {
  FuzzyTunerParams p = params_with_all(kFuzzyNZ);
  p.rules.dlambda_code[3][2] = kFuzzyPM;  // (ZO, NS) h 0.25
  p.rules.dlambda_code[3][3] = kFuzzyPZ;  // (ZO, ZO) h 0.5
  p.rules.dlambda_code[4][2] = kFuzzyNM;  // (PS, NS) h 0.25
  p.rules.dlambda_code[4][3] = kFuzzyPB;  // (PS, ZO) h 0.5
  // A(0.25) = 0.4375, A(0.5) = 0.75:
  // y = (2*0.4375 + 0.25*0.75 - 2*0.4375 + 3*0.75) / (2*0.4375 + 2*0.75) = 2.4375 / 2.375.
  EXPECT_NEAR(fuzzy_infer(p, 0.5F, -0.25F).y_dlambda, 2.4375F / 2.375F, 1e-5F);
}

TEST(FuzzyTuner, InputsBeyondTheUniverseSaturate) {
  FuzzyTunerParams p = params_with_all(kFuzzyNZ);
  p.rules.dw_code[6][0] = kFuzzyPM;  // (s PB, s' NB)
  EXPECT_NEAR(fuzzy_infer(p, 40.0F, -1e6F).y_dw, 2.0F, 1e-6F);
  EXPECT_NEAR(fuzzy_infer(p, 3.0F, -3.0F).y_dw, 2.0F, 1e-6F);
}

TEST(FuzzyTuner, StepScalesInputsAndOutputs) {
  FuzzyTunerParams p = params_with_all(kFuzzyNZ);
  p.rules.dw_code[3][3] = kFuzzyPB;
  p.rules.dw_code[4][3] = kFuzzyNS;
  p.rules.dlambda_code[3][3] = kFuzzyPB;
  p.rules.dlambda_code[4][3] = kFuzzyNS;
  p.k_s = 0.05F;       // s = 10 mm/s -> 0.5
  p.k_s_dot = 0.001F;  // s' = 0 -> 0
  p.k_dw_pm_s = 200.0F;
  p.k_dlambda_pm = 3.0F;
  const FuzzyTunerOutput out = fuzzy_tuner_step(p, 10.0F, 0.0F);
  EXPECT_NEAR(out.dw_pm_s, 200.0F, 1e-3F);
  EXPECT_NEAR(out.dlambda_pm, 3.0F, 1e-5F);
  const FuzzyTunerOutput nan_out = fuzzy_tuner_step(p, std::nanf(""), 0.0F);
  EXPECT_EQ(nan_out.dw_pm_s, 0.0F);
  EXPECT_EQ(nan_out.dlambda_pm, 0.0F);
}

TEST(FuzzyTuner, RuleTableSurvivesEncodeDecode) {
  std::mt19937 rng(42U);
  FuzzyRuleTable t{};
  for (uint32_t i = 0U; i < 7U; ++i) {
    for (uint32_t j = 0U; j < 7U; ++j) {
      t.dw_code[i][j] = static_cast<uint8_t>(rng() % 8U);
      t.dlambda_code[i][j] = static_cast<uint8_t>(rng() % 8U);
    }
  }
  uint8_t bits[kFuzzyRuleBits];
  fuzzy_rules_encode(t, bits);
  static_assert(kFuzzyRuleBits == 294U, "2 x 3 x 49 bits (Table 3.2)");
  int ones = 0;
  for (uint8_t b : bits) {
    ASSERT_TRUE(b == 0U || b == 1U);
    ones += b;
  }
  EXPECT_GT(ones, 0);
  // Layout: dW codes first, MSB first; dlambda codes from bit 147.
  EXPECT_EQ((bits[0] << 2) | (bits[1] << 1) | bits[2], t.dw_code[0][0]);
  EXPECT_EQ((bits[147] << 2) | (bits[148] << 1) | bits[149], t.dlambda_code[0][0]);
  EXPECT_EQ((bits[144] << 2) | (bits[145] << 1) | bits[146], t.dw_code[6][6]);
  FuzzyRuleTable back{};
  fuzzy_rules_decode(bits, back);
  for (uint32_t i = 0U; i < 7U; ++i) {
    for (uint32_t j = 0U; j < 7U; ++j) {
      EXPECT_EQ(back.dw_code[i][j], t.dw_code[i][j]);
      EXPECT_EQ(back.dlambda_code[i][j], t.dlambda_code[i][j]);
    }
  }
}

TEST(FuzzyTuner, AntisymmetricTableGivesOddSymmetricOutput) {
  // Table with T(6-i, 6-j) = 7 - T(i, j) (NB <-> PB, ..., NZ <-> PZ) and odd-symmetric output
  // centres: y(-a, -b) = -y(a, b) wherever the centre rule (ZO, ZO) does not fire; that rule
  // is its own mirror and, having no zero set among the eight outputs, cannot be odd.
  std::mt19937 rng(3U);
  FuzzyTunerParams p = params_with_all(kFuzzyNZ);
  for (uint32_t i = 0U; i < 7U; ++i) {
    for (uint32_t j = 0U; j < 7U; ++j) {
      if ((i * 7U + j) < 24U) {
        const uint8_t c = static_cast<uint8_t>(rng() % 8U);
        p.rules.dw_code[i][j] = c;
        p.rules.dw_code[6U - i][6U - j] = static_cast<uint8_t>(7U - c);
        const uint8_t d = static_cast<uint8_t>(rng() % 8U);
        p.rules.dlambda_code[i][j] = d;
        p.rules.dlambda_code[6U - i][6U - j] = static_cast<uint8_t>(7U - d);
      }
    }
  }
  int checked = 0;
  for (float a = -3.4F; a <= 3.4F; a += 0.17F) {
    for (float b = -3.4F; b <= 3.4F; b += 0.23F) {
      if (std::fabs(a) < 1.0F && std::fabs(b) < 1.0F) {
        continue;  // centre rule fires
      }
      const FuzzyCrisp y = fuzzy_infer(p, a, b);
      const FuzzyCrisp m = fuzzy_infer(p, -a, -b);
      EXPECT_NEAR(y.y_dw, -m.y_dw, 1e-5F) << a << " " << b;
      EXPECT_NEAR(y.y_dlambda, -m.y_dlambda, 1e-5F) << a << " " << b;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(FuzzyTuner, HandDesignedTableIsEvenSymmetric) {
  // The hand-designed rule base (kDefaultFuzzyRuleCodes) is even-symmetric by construction; the
  // GA-tuned default (docs/TUNING.md) is learned freely over all 294 bits, as in the thesis.
  const FuzzyTunerParams p = hand_tuned_actuator_calibration().asmc.fuzzy;
  for (float a = -3.0F; a <= 3.0F; a += 0.37F) {
    for (float b = -3.0F; b <= 3.0F; b += 0.41F) {
      EXPECT_NEAR(fuzzy_infer(p, a, b).y_dw, fuzzy_infer(p, -a, -b).y_dw, 1e-5F);
    }
  }
}
