// Small float helpers used all over tcu/. Written out rather than taken from <algorithm>
// so every conversion is explicit and nothing promotes to double.
#ifndef AMTCAL_TCU_SCALAR_HPP
#define AMTCAL_TCU_SCALAR_HPP

namespace amtcal {
namespace tcu {

/// True for every float except NaN and +/-inf. The comparison form (x - x == 0) also works
/// with -ffast-math, where std::isfinite may be folded to true.
constexpr bool is_finite(float x) { return (x - x) == 0.0F; }

constexpr float clamp(float x, float lo, float hi) { return (x < lo) ? lo : ((x > hi) ? hi : x); }

constexpr float abs_f(float x) { return (x < 0.0F) ? -x : x; }

/// sign(0) = 0, as the sliding-mode equations of the thesis use it.
constexpr float sign_f(float x) { return (x > 0.0F) ? 1.0F : ((x < 0.0F) ? -1.0F : 0.0F); }

/// x if it is finite, otherwise the fallback: keeps NaN/inf away from actuators.
constexpr float finite_or(float x, float fallback) { return is_finite(x) ? x : fallback; }

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SCALAR_HPP
