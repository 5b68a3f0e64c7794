// Comfort / middle / sport picks on hand-made (D, tsyn) fronts; the expected picks are worked
// out by hand in the comments from the rule in front_picks.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "amtcal/calib/opt/front_picks.hpp"

using namespace amtcal::calib::opt;

TEST(FrontPicks, ConvexFrontPicksEndsAndTheNormalizedKnee) {
  // D in m/s^3, tsyn in ms. Ranges: D 1..10 (9), tsyn 100..300 (200). Normalized:
  // (0, 1), (1/9, 0.5), (1/3, 0.25), (1, 0); 1 - D' - t' = 0, 0.389, 0.417, 0.
  const std::vector<Vector> f{{4.0, 150.0}, {10.0, 100.0}, {1.0, 300.0}, {2.0, 200.0}};
  const FrontPicks p = pick_front(f);
  EXPECT_EQ(p.comfort, 2u);
  EXPECT_EQ(p.sport, 1u);
  EXPECT_EQ(p.middle, 0u);
  EXPECT_NEAR(p.knee_distance, (1.0 - 1.0 / 3.0 - 0.25) / std::sqrt(2.0), 1e-12);
}

TEST(FrontPicks, PicksAndKneeDistanceDoNotDependOnUnits) {
  // The same front as above in another order; rescaling either objective (ms -> s, or D by
  // 1e4) keeps every pick and the normalized knee distance.
  std::vector<Vector> f{{1.0, 300.0}, {2.0, 200.0}, {4.0, 150.0}, {10.0, 100.0}};
  const FrontPicks p = pick_front(f);
  EXPECT_EQ(p.comfort, 0u);
  EXPECT_EQ(p.middle, 2u);
  EXPECT_EQ(p.sport, 3u);
  for (Vector& v : f) v[1] *= 1e-3;  // ms -> s
  for (int scale = 0; scale < 2; ++scale) {
    const FrontPicks q = pick_front(f);
    EXPECT_EQ(q.comfort, 0u);
    EXPECT_EQ(q.middle, 2u);
    EXPECT_EQ(q.sport, 3u);
    EXPECT_NEAR(q.knee_distance, p.knee_distance, 1e-12);
    for (Vector& v : f) v[0] *= 1e4;
  }
}

TEST(FrontPicks, DominatedPointsAreNeverPicked) {
  // (3, 95) has the sport end's D but a longer tsyn, (0.5, 510) the comfort end's D but a
  // longer tsyn: both dominated. Normalized by D 0.5..3 (2.5) and tsyn 90..500 (410):
  // (1, 320) -> (0.2, 0.561), 1 - D' - t' = 0.239; (2, 200) -> (0.6, 0.268), 0.132.
  const std::vector<Vector> f{{3.0, 95.0}, {0.5, 510.0}, {2.0, 200.0}, {3.0, 90.0}, {1.0, 320.0}, {0.5, 500.0}};
  const FrontPicks p = pick_front(f);
  EXPECT_EQ(p.comfort, 5u);
  EXPECT_EQ(p.sport, 3u);
  EXPECT_EQ(p.middle, 4u);
  EXPECT_NEAR(p.knee_distance, (1.0 - 0.2 - 230.0 / 410.0) / std::sqrt(2.0), 1e-12);
  // With only the two ends non-dominated, a dominated point is no knee even though it is the
  // only other point: (1.2, 205) is dominated by the comfort end (1, 200).
  const FrontPicks q = pick_front({{5.0, 100.0}, {1.0, 200.0}, {1.2, 205.0}});
  EXPECT_EQ(q.comfort, 1u);
  EXPECT_EQ(q.middle, 1u);
}

TEST(FrontPicks, StraightFrontTakesTheMostBalancedPoint) {
  // All on D' + t' = 1: every distance is 0, the tie goes to |D' - t'| smallest, (2, 2).
  const std::vector<Vector> f{{0.0, 4.0}, {1.0, 3.0}, {3.0, 1.0}, {2.0, 2.0}, {4.0, 0.0}};
  const FrontPicks p = pick_front(f);
  EXPECT_EQ(p.comfort, 0u);
  EXPECT_EQ(p.sport, 4u);
  EXPECT_EQ(p.middle, 3u);
  EXPECT_NEAR(p.knee_distance, 0.0, 1e-12);
}

TEST(FrontPicks, ConcaveFrontTakesThePointNearestTheLine) {
  // (0.6, 0.8) and (0.9, 0.5) both lie 0.4/sqrt(2) beyond the line; the more balanced
  // (|0.6 - 0.8| = 0.2 < 0.4) is the middle.
  const std::vector<Vector> f{{0.0, 1.0}, {0.9, 0.5}, {0.6, 0.8}, {1.0, 0.0}};
  const FrontPicks p = pick_front(f);
  EXPECT_EQ(p.middle, 2u);
  EXPECT_NEAR(p.knee_distance, -0.4 / std::sqrt(2.0), 1e-12);
}

TEST(FrontPicks, TwoPointsHaveNoKneeAndOnePointIsAllThree) {
  const FrontPicks two = pick_front({{5.0, 100.0}, {1.0, 200.0}});
  EXPECT_EQ(two.comfort, 1u);
  EXPECT_EQ(two.sport, 0u);
  EXPECT_EQ(two.middle, 1u);  // = comfort
  EXPECT_EQ(two.knee_distance, 0.0);
  // Copies of the ends are the ends, not knees; equal points go to the lower index.
  const FrontPicks copies = pick_front({{5.0, 100.0}, {1.0, 200.0}, {5.0, 100.0}, {1.0, 200.0}});
  EXPECT_EQ(copies.comfort, 1u);
  EXPECT_EQ(copies.sport, 0u);
  EXPECT_EQ(copies.middle, 1u);
  const FrontPicks one = pick_front({{2.0, 150.0}, {2.0, 150.0}});
  EXPECT_EQ(one.comfort, 0u);
  EXPECT_EQ(one.middle, 0u);
  EXPECT_EQ(one.sport, 0u);
}

TEST(FrontPicks, RejectsEmptyWrongSizeAndNonFiniteInput) {
  EXPECT_THROW(pick_front({}), std::invalid_argument);
  EXPECT_THROW(pick_front({{1.0, 2.0}, {1.0, 2.0, 3.0}}), std::invalid_argument);
  EXPECT_THROW(pick_front({{1.0, std::numeric_limits<double>::quiet_NaN()}}), std::invalid_argument);
  EXPECT_THROW(pick_front({{std::numeric_limits<double>::infinity(), 1.0}}), std::invalid_argument);
}
