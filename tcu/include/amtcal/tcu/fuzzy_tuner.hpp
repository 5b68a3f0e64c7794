// Fuzzy tuner of the FSMPC (thesis §3.2.2, Fig. 3.8, 3.11-3.13, Table 3.4): adapts the
// super-twisting gains W and lambda on line from the sliding vector (s, s').
//  * fuzzification: s and s' scaled by K_s, K_s' and clamped to [-3, 3]; seven triangular
//    sets NB..PB centred at -3..3 with half-width 1 (Fig. 3.12), so at most 2 x 2 rules fire;
//  * inference: rule strength h = min(mu_s, mu_s') (AND = min); implication = min (each
//    output set is clipped at h, Mamdani);
//  * output sets: eight symmetric triangles NB, NM, NS, NZ, PZ, PS, PM, PB (codes 000..111)
//    with calibratable centres b_k and common half-width w; the area of a set clipped at h is
//    w h (2 - h) and its centroid is b_k;
//  * defuzzification: centre of gravity, eq. 3.16: y = sum(b_i A_i) / sum(A_i);
//  * output scaling: dW = K_dW y_W, dlambda = K_dlambda y_lambda.
// The rule table is what the GA's third stage optimizes: 2 outputs x 3 bits x 49 rules = 294
// bits (Table 3.2), see fuzzy_rules_encode / fuzzy_rules_decode. The tuner has no memory, so
// it has no state struct; its step is a pure function of params and inputs.
#ifndef AMTCAL_TCU_FUZZY_TUNER_HPP
#define AMTCAL_TCU_FUZZY_TUNER_HPP

#include <cstdint>

namespace amtcal {
namespace tcu {

constexpr uint32_t kFuzzyInputSets = 7U;   ///< NB NM NS ZO PS PM PB
constexpr uint32_t kFuzzyOutputSets = 8U;  ///< NB NM NS NZ PZ PS PM PB = codes 0..7
constexpr uint32_t kFuzzyCodeBits = 3U;
constexpr uint32_t kFuzzyRuleCount = kFuzzyInputSets * kFuzzyInputSets;     // 49
constexpr uint32_t kFuzzyRuleBits = 2U * kFuzzyCodeBits * kFuzzyRuleCount;  // 294
constexpr float kFuzzyInputLimit = 3.0F;                                    ///< scaled universe [-3, 3]

/// Output set codes (Table 3.4 notation; binary 000..111 as in §3.3.2).
enum FuzzyOutputCode : uint8_t {
  kFuzzyNB = 0U,
  kFuzzyNM = 1U,
  kFuzzyNS = 2U,
  kFuzzyNZ = 3U,
  kFuzzyPZ = 4U,
  kFuzzyPS = 5U,
  kFuzzyPM = 6U,
  kFuzzyPB = 7U
};

/// Rule consequents, indexed [set of s][set of s'] with sets 0 = NB .. 6 = PB.
struct FuzzyRuleTable {
  uint8_t dw_code[kFuzzyInputSets][kFuzzyInputSets];       ///< consequent for dW, 0..7
  uint8_t dlambda_code[kFuzzyInputSets][kFuzzyInputSets];  ///< consequent for dlambda, 0..7
};

}  // namespace tcu
}  // namespace amtcal

// struct FuzzyTunerParams, generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/fuzzy_tuner_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct FuzzyTunerOutput {
  float dw_pm_s;     ///< increment of W
  float dlambda_pm;  ///< increment of lambda
};

/// Centre-of-gravity outputs on [-3, 3] before the K_dW / K_dlambda scaling.
struct FuzzyCrisp {
  float y_dw;
  float y_dlambda;
};

/// Fuzzification + inference + COG (eq. 3.16) on already scaled inputs (clamped to [-3, 3]).
FuzzyCrisp fuzzy_infer(const FuzzyTunerParams& params, float s_scaled, float s_dot_scaled);

/// The whole tuner: scaling, inference, COG, output scaling. Non-finite inputs give zero.
FuzzyTunerOutput fuzzy_tuner_step(const FuzzyTunerParams& params, float s, float s_dot);

/// GA coding: bit k of the string is bits[k] (0 or 1). Layout: the 49 dW codes, then the 49
/// dlambda codes, rules in row-major order (s set major, s' set minor), 3 bits each, most
/// significant bit first.
void fuzzy_rules_encode(const FuzzyRuleTable& rules, uint8_t (&bits)[kFuzzyRuleBits]);

/// Inverse of fuzzy_rules_encode; any non-zero byte counts as a 1 (every 3-bit code is valid).
void fuzzy_rules_decode(const uint8_t (&bits)[kFuzzyRuleBits], FuzzyRuleTable& rules);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_FUZZY_TUNER_HPP
