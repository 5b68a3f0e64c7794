// Road load against thesis eq. 6.1 with Table A.9, written out here.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/plant/road_load.hpp"

using namespace amtcal::plant;

namespace {
// eq. 6.1 (force part), Table A.9: f_R 0.023, m 1060 kg, ρ_L 1.2041, c_W 0.26, A 2.31 m².
double eq61_N(double v, double alpha) {
  const double m = 1060.0, g = 9.81;
  return 0.023 * m * g * std::cos(alpha) + 0.5 * 1.2041 * 0.26 * 2.31 * v * v + m * g * std::sin(alpha);
}
}  // namespace

TEST(RoadLoad, EqualsEq61AtSeveralSpeedsAndGrades) {
  const VehicleParams p;
  for (double v : {0.5, 2.0, 10.0, 27.8, 45.0}) {
    for (double alpha : {0.0, std::atan(0.05), std::atan(0.12), -std::atan(0.08)}) {
      EXPECT_NEAR(road_load_N(p, v, alpha), eq61_N(v, alpha), 1e-9 * eq61_N(std::abs(v), std::abs(alpha)) + 1e-9)
          << v << " " << alpha;
    }
  }
  // A worked number: 100 km/h on the flat, 239.17 N rolling + 279.00 N aero.
  EXPECT_NEAR(road_load_N(p, 100.0 / 3.6, 0.0), 239.17 + 279.00, 0.1);
}

TEST(RoadLoad, OpposesTheMotionInReverseAndIsSmoothThroughStandstill) {
  const VehicleParams p;
  EXPECT_NEAR(road_load_N(p, -5.0, 0.0), -eq61_N(5.0, 0.0), 1e-9);
  EXPECT_EQ(road_load_N(p, 0.0, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(road_load_N(p, std::nan(""), 0.0)));
  // Grade force remains at standstill (uphill pulls back).
  EXPECT_NEAR(road_load_N(p, 0.0, 0.1), 1060.0 * 9.81 * std::sin(0.1), 1e-9);
  // Continuous: no jump across v = 0.
  double previous = road_load_N(p, -0.05, 0.0);
  for (int i = -49; i <= 50; ++i) {
    const double f = road_load_N(p, i * 1e-3, 0.0);
    EXPECT_LT(std::abs(f - previous), 0.023 * 1060.0 * 9.81 * 0.15);
    EXPECT_GE(f, previous);
    previous = f;
  }
}
