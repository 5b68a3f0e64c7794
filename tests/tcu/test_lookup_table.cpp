// Interpolation at, between and beyond breakpoints, and with NaN, against values computed
// by hand from the definition of linear interpolation.
#include <gtest/gtest.h>

#include <limits>

#include "amtcal/tcu/lookup_table.hpp"

using amtcal::tcu::interpolate_curve;
using amtcal::tcu::interpolate_map;

namespace {
constexpr float kX[4] = {1000.0F, 1500.0F, 2500.0F, 4000.0F};
constexpr float kY[4] = {90.0F, 108.0F, 118.0F, 124.0F};
}  // namespace

TEST(LookupTable, CurveHitsBreakpointsExactly) {
  for (int i = 0; i < 4; ++i) {
    EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, kX[i]), kY[i]);
  }
}

TEST(LookupTable, CurveInterpolatesLinearlyBetweenBreakpoints) {
  // 2000 is half way between 1500 and 2500: (108 + 118) / 2.
  EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, 2000.0F), 113.0F);
  // 1100 is a fifth of the way from 1000 to 1500: 90 + 0.2 * 18.
  EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, 1100.0F), 93.6F);
}

TEST(LookupTable, CurveClampsOffScaleAndNaN) {
  EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, 0.0F), 90.0F);
  EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, 9000.0F), 124.0F);
  EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, std::numeric_limits<float>::quiet_NaN()), 90.0F);
  EXPECT_FLOAT_EQ(interpolate_curve(kX, kY, std::numeric_limits<float>::infinity()), 90.0F);
}

TEST(LookupTable, MapIsBilinear) {
  constexpr float x[2] = {0.0F, 10.0F};
  constexpr float y[3] = {0.0F, 1.0F, 2.0F};
  // z = 2x + 5y + 1 is reproduced exactly by bilinear interpolation.
  constexpr float z[3][2] = {{1.0F, 21.0F}, {6.0F, 26.0F}, {11.0F, 31.0F}};
  EXPECT_FLOAT_EQ(interpolate_map(x, y, z, 2.5F, 0.5F), 2.0F * 2.5F + 5.0F * 0.5F + 1.0F);
  EXPECT_FLOAT_EQ(interpolate_map(x, y, z, 7.0F, 1.75F), 2.0F * 7.0F + 5.0F * 1.75F + 1.0F);
  // Beyond both axes: the corner value.
  EXPECT_FLOAT_EQ(interpolate_map(x, y, z, 50.0F, 9.0F), 31.0F);
  EXPECT_FLOAT_EQ(interpolate_map(x, y, z, -5.0F, -9.0F), 1.0F);
}

TEST(LookupTable, UsableAtCompileTime) {
  constexpr float v = interpolate_curve(kX, kY, 3250.0F);
  static_assert(v > 120.9F && v < 121.1F, "half way between 118 and 124");
  EXPECT_FLOAT_EQ(v, 121.0F);
}
