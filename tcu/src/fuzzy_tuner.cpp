#include "amtcal/tcu/fuzzy_tuner.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

/// The two input sets an input on [-3, 3] belongs to: triangles of half-width 1 centred on
/// the integers, so x lies between set `lower` (membership 1 - f) and `lower + 1` (f).
struct Fuzzified {
  uint32_t lower;
  float fraction;
};

Fuzzified fuzzify(float x_scaled) {
  const float x = clamp(x_scaled, -kFuzzyInputLimit, kFuzzyInputLimit) + kFuzzyInputLimit;  // [0, 6]
  uint32_t lower = static_cast<uint32_t>(x);  // truncation = floor for x >= 0
  if (lower > (kFuzzyInputSets - 2U)) {
    lower = kFuzzyInputSets - 2U;  // x = 6 exactly: set PB with membership 1
  }
  const float fraction = clamp(x - static_cast<float>(lower), 0.0F, 1.0F);
  return Fuzzified{lower, fraction};
}

/// Area of a symmetric triangle of half-width w and height 1 clipped at h (min implication).
constexpr float clipped_area(float h, float w) { return w * h * (2.0F - h); }

constexpr float min_f(float a, float b) { return (a < b) ? a : b; }

}  // namespace

FuzzyCrisp fuzzy_infer(const FuzzyTunerParams& params, float s_scaled, float s_dot_scaled) {
  const Fuzzified fs = fuzzify(s_scaled);
  const Fuzzified fd = fuzzify(s_dot_scaled);
  const float mu_s[2] = {1.0F - fs.fraction, fs.fraction};
  const float mu_d[2] = {1.0F - fd.fraction, fd.fraction};
  float num_w = 0.0F;
  float num_l = 0.0F;
  float den = 0.0F;
  // Only the (at most) 2 x 2 rules with non-zero strength contribute to eq. 3.16.
  for (uint32_t a = 0U; a < 2U; ++a) {
    for (uint32_t b = 0U; b < 2U; ++b) {
      const float h = min_f(mu_s[a], mu_d[b]);
      if (h > 0.0F) {
        const float area = clipped_area(h, params.output_half_width);
        const uint32_t row = fs.lower + a;
        const uint32_t col = fd.lower + b;
        const uint32_t code_w = static_cast<uint32_t>(params.rules.dw_code[row][col]) & 7U;
        const uint32_t code_l = static_cast<uint32_t>(params.rules.dlambda_code[row][col]) & 7U;
        num_w += params.output_centre[code_w] * area;
        num_l += params.output_centre[code_l] * area;
        den += area;
      }
    }
  }
  if (!(den > 0.0F)) {
    return FuzzyCrisp{0.0F, 0.0F};
  }
  return FuzzyCrisp{num_w / den, num_l / den};
}

FuzzyTunerOutput fuzzy_tuner_step(const FuzzyTunerParams& params, float s, float s_dot) {
  if (!is_finite(s) || !is_finite(s_dot)) {
    return FuzzyTunerOutput{0.0F, 0.0F};
  }
  const FuzzyCrisp y = fuzzy_infer(params, params.k_s * s, params.k_s_dot * s_dot);
  return FuzzyTunerOutput{finite_or(params.k_dw_pm_s * y.y_dw, 0.0F),
                          finite_or(params.k_dlambda_pm * y.y_dlambda, 0.0F)};
}

void fuzzy_rules_encode(const FuzzyRuleTable& rules, uint8_t (&bits)[kFuzzyRuleBits]) {
  constexpr uint32_t kHalf = kFuzzyCodeBits * kFuzzyRuleCount;  // 147 bits per output
  for (uint32_t r = 0U; r < kFuzzyRuleCount; ++r) {
    const uint32_t row = r / kFuzzyInputSets;
    const uint32_t col = r % kFuzzyInputSets;
    const uint32_t code_w = static_cast<uint32_t>(rules.dw_code[row][col]) & 7U;
    const uint32_t code_l = static_cast<uint32_t>(rules.dlambda_code[row][col]) & 7U;
    for (uint32_t k = 0U; k < kFuzzyCodeBits; ++k) {
      const uint32_t shift = kFuzzyCodeBits - 1U - k;  // MSB first
      bits[(r * kFuzzyCodeBits) + k] = static_cast<uint8_t>((code_w >> shift) & 1U);
      bits[kHalf + (r * kFuzzyCodeBits) + k] = static_cast<uint8_t>((code_l >> shift) & 1U);
    }
  }
}

void fuzzy_rules_decode(const uint8_t (&bits)[kFuzzyRuleBits], FuzzyRuleTable& rules) {
  constexpr uint32_t kHalf = kFuzzyCodeBits * kFuzzyRuleCount;
  for (uint32_t r = 0U; r < kFuzzyRuleCount; ++r) {
    uint32_t code_w = 0U;
    uint32_t code_l = 0U;
    for (uint32_t k = 0U; k < kFuzzyCodeBits; ++k) {
      code_w = (code_w << 1U) | ((bits[(r * kFuzzyCodeBits) + k] != 0U) ? 1U : 0U);
      code_l = (code_l << 1U) | ((bits[kHalf + (r * kFuzzyCodeBits) + k] != 0U) ? 1U : 0U);
    }
    rules.dw_code[r / kFuzzyInputSets][r % kFuzzyInputSets] = static_cast<uint8_t>(code_w);
    rules.dlambda_code[r / kFuzzyInputSets][r % kFuzzyInputSets] = static_cast<uint8_t>(code_l);
  }
}

}  // namespace tcu
}  // namespace amtcal
