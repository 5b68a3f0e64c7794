// Linear interpolation over fixed-size breakpoint tables, the one interpolation routine of
// tcu/ (calibration maps, shift lines, engine maps). Sizes are template parameters; input
// beyond the axis clamps to the edge value; a NaN input returns the first value.
#ifndef AMTCAL_TCU_LOOKUP_TABLE_HPP
#define AMTCAL_TCU_LOOKUP_TABLE_HPP

#include <cstdint>

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

/// Position of u on a strictly increasing axis: segment index i (x[i] <= u <= x[i+1]) and
/// fraction in [0, 1]. Off-scale and NaN inputs clamp.
struct AxisPosition {
  uint32_t index;
  float fraction;
};

/// The one axis search: `count` strictly increasing breakpoints at `axis` (count >= 2;
/// fewer gives index 0, fraction 0). Bounded: at most count - 2 iterations.
constexpr AxisPosition locate_in(const float* axis, uint32_t count, float u) {
  if ((count < 2U) || !is_finite(u) || (u <= axis[0])) {
    return AxisPosition{0U, 0.0F};
  }
  if (u >= axis[count - 1U]) {
    return AxisPosition{count - 2U, 1.0F};
  }
  uint32_t i = 0U;
  while ((i < (count - 2U)) && (u > axis[i + 1U])) {
    ++i;
  }
  const float span = axis[i + 1U] - axis[i];
  const float fraction = (span > 0.0F) ? ((u - axis[i]) / span) : 0.0F;
  return AxisPosition{i, clamp(fraction, 0.0F, 1.0F)};
}

template <uint32_t N>
constexpr AxisPosition locate(const float (&axis)[N], float u) {
  static_assert(N >= 2U, "an interpolation axis needs at least two breakpoints");
  return locate_in(&axis[0], N, u);
}

constexpr float lerp(float a, float b, float fraction) { return a + ((b - a) * fraction); }

/// y(u) on a curve (KENNLINIE): axis x[N], values y[N].
template <uint32_t N>
constexpr float interpolate_curve(const float (&x)[N], const float (&y)[N], float u) {
  const AxisPosition p = locate(x, u);
  return lerp(y[p.index], y[p.index + 1U], p.fraction);
}

/// z(u, v) on a map (KENNFELD): axes x[NX], y[NY], values z[NY][NX] (row = y breakpoint).
template <uint32_t NX, uint32_t NY>
constexpr float interpolate_map(const float (&x)[NX], const float (&y)[NY], const float (&z)[NY][NX], float u,
                                float v) {
  const AxisPosition px = locate(x, u);
  const AxisPosition py = locate(y, v);
  const float low = lerp(z[py.index][px.index], z[py.index][px.index + 1U], px.fraction);
  const float high = lerp(z[py.index + 1U][px.index], z[py.index + 1U][px.index + 1U], px.fraction);
  return lerp(low, high, py.fraction);
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_LOOKUP_TABLE_HPP
