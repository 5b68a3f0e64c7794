// eq. 3.4 in the hub frame: checked against the thesis's 1->2 example, synchronous speeds in
// every gear, the sign convention of eq. 4.1 (negative in upshifts) and the 3/4 swap.
#include "amtcal/tcu/sync_speed_difference.hpp"

#include <gtest/gtest.h>

namespace amtcal::tcu {
namespace {

constexpr double kRadPerRpm = 3.14159265358979323846 / 30.0;

TEST(SyncSpeedDifference, OneToTwoUpshiftAt1660IsTheOrderOfFigure323) {
  // SPEC §4.3: n1 = 1660 1/min in 1st, so n2 = 1660 / 3.455 = 480.5 1/min with the 1/2 hub on
  // the output shaft; the 2nd idler turns with n1 / 1.955: pi/30 (480.5 - 849.1) = -38.6 rad/s.
  const float dw = sync_speed_difference_rad_s(Gear::Second, 1660.0F, 480.46F);
  EXPECT_NEAR(dw, kRadPerRpm * (480.46 - 1660.0 / 1.955), 1e-3);
  EXPECT_NEAR(dw, -38.6F, 0.1F);
}

TEST(SyncSpeedDifference, IsZeroAtSynchronousSpeedInEveryGear) {
  for (const Gear g : {Gear::First, Gear::Second, Gear::Third, Gear::Fourth, Gear::Fifth, Gear::Reverse}) {
    const float n2 = 1000.0F;
    EXPECT_NEAR(sync_speed_difference_rad_s(g, n2 * gear_ratio(g), n2), 0.0F, 1e-3F) << static_cast<int>(g);
  }
  EXPECT_EQ(sync_speed_difference_rad_s(Gear::Neutral, 2000.0F, 500.0F), 0.0F);
}

TEST(SyncSpeedDifference, IsNegativeInEveryUpshiftAndPositiveInEveryDownshift) {
  const float n2 = 800.0F;
  for (uint32_t k = 1U; k < kHighestForwardGear; ++k) {
    const Gear from = forward_gear(k);
    const Gear to = forward_gear(k + 1U);
    // Upshift: n1 still at the lower gear's speed; downshift: n1 at the higher gear's.
    EXPECT_LT(sync_speed_difference_rad_s(to, n2 * gear_ratio(from), n2), 0.0F) << "upshift to " << k + 1U;
    EXPECT_GT(sync_speed_difference_rad_s(from, n2 * gear_ratio(to), n2), 0.0F) << "downshift to " << k;
  }
}

TEST(SyncSpeedDifference, ThirdAndFourthSwapTheProductsBecauseTheirHubIsOnTheInputShaft) {
  // 3->4 upshift at n2 = 1000 1/min: the hub turns with n1 = 1182, the 4th idler with
  // n2 * 0.813 = 813 1/min; the magnitude is the hub-idler slip pi/30 * 369 = 38.6 rad/s.
  EXPECT_FALSE(sync_hub_on_output_shaft(Gear::Third));
  EXPECT_FALSE(sync_hub_on_output_shaft(Gear::Fourth));
  EXPECT_TRUE(sync_hub_on_output_shaft(Gear::Fifth));
  EXPECT_NEAR(sync_speed_difference_rad_s(Gear::Fourth, 1182.0F, 1000.0F), kRadPerRpm * (813.0 - 1182.0), 1e-3);
  // 1->2 at the same n2: the hub turns with n2 = 1000, the 2nd idler with n1 / 1.955.
  EXPECT_NEAR(sync_speed_difference_rad_s(Gear::Second, 3455.0F, 1000.0F), kRadPerRpm * (1000.0 - 3455.0 / 1.955),
              1e-3);
}

}  // namespace
}  // namespace amtcal::tcu
