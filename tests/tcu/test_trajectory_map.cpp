// Table lookup of trajectory maps at, between and beyond breakpoints, against hand values.
#include <gtest/gtest.h>

#include "amtcal/tcu/trajectory_map.hpp"

using namespace amtcal::tcu;

namespace {
// Curve over shift speed: comfort t1 100 -> 200 ms from 1000 to 3000 1/min.
constexpr float kX[2] = {1000.0F, 3000.0F};
constexpr float kY[1] = {0.0F};
constexpr TrajectoryDurations kCurve[6] = {{100.0F, 200.0F, 150.0F}, {200.0F, 240.0F, 170.0F},  // comfort
                                           {90.0F, 180.0F, 80.0F},   {90.0F, 180.0F, 80.0F},    // middle
                                           {76.0F, 84.0F, 82.0F},    {70.0F, 80.0F, 80.0F}};    // sport
// Map over shift speed x torque: t = 10 + 0.01 * speed + 1 * torque (bilinear reproduces it).
constexpr float kX2[3] = {1000.0F, 2000.0F, 4000.0F};
constexpr float kY2[2] = {0.0F, 100.0F};
constexpr TrajectoryDurations v(float s, float q) { return {10.0F + 0.01F * s + q, 1.0F, 1.0F}; }
constexpr TrajectoryDurations kMap[18] = {
    v(1000, 0), v(2000, 0), v(4000, 0), v(1000, 100), v(2000, 100), v(4000, 100),   // comfort
    v(1000, 0), v(2000, 0), v(4000, 0), v(1000, 100), v(2000, 100), v(4000, 100),   // middle
    v(1000, 0), v(2000, 0), v(4000, 0), v(1000, 100), v(2000, 100), v(4000, 100)};  // sport
constexpr TrajectoryMap kMaps[2] = {
    {Gear::First, Gear::Second, ShiftKind::PowerUpshift, 2U, &kX[0], 1U, &kY[0], &kCurve[0]},
    {Gear::Third, Gear::Second, ShiftKind::OverrunDownshift, 3U, &kX2[0], 2U, &kY2[0], &kMap[0]},
};
constexpr TrajectoryMapSet kSet{&kMaps[0], 2U};

TrajectoryDurations get(DrivingMode mode, float speed, float torque = 0.0F) {
  TrajectoryDurations d{};
  EXPECT_TRUE(lookup_trajectory(kSet, Gear::First, Gear::Second, ShiftKind::PowerUpshift, mode, speed, torque, d));
  return d;
}
}  // namespace

TEST(TrajectoryMap, CurveAtBetweenAndBeyondBreakpoints) {
  EXPECT_FLOAT_EQ(get(DrivingMode::Comfort, 1000.0F).t1_ms, 100.0F);
  EXPECT_FLOAT_EQ(get(DrivingMode::Comfort, 3000.0F).t2_ms, 240.0F);
  EXPECT_FLOAT_EQ(get(DrivingMode::Comfort, 1500.0F).t1_ms, 125.0F);  // a quarter of the way
  EXPECT_FLOAT_EQ(get(DrivingMode::Comfort, 500.0F).t1_ms, 100.0F);   // clamped below
  EXPECT_FLOAT_EQ(get(DrivingMode::Comfort, 9000.0F).t3_ms, 170.0F);  // clamped above
  EXPECT_FLOAT_EQ(get(DrivingMode::Sport, 2000.0F).t1_ms, 73.0F);
  EXPECT_FLOAT_EQ(get(DrivingMode::Middle, 2000.0F).t2_ms, 180.0F);
}

TEST(TrajectoryMap, MapIsBilinearInSpeedAndTorque) {
  TrajectoryDurations d{};
  ASSERT_TRUE(lookup_trajectory(kSet, Gear::Third, Gear::Second, ShiftKind::OverrunDownshift, DrivingMode::Middle,
                                3000.0F, 25.0F, d));
  EXPECT_FLOAT_EQ(d.t1_ms, 10.0F + 30.0F + 25.0F);
  ASSERT_TRUE(lookup_trajectory(kSet, Gear::Third, Gear::Second, ShiftKind::OverrunDownshift, DrivingMode::Sport,
                                5000.0F, -50.0F, d));
  EXPECT_FLOAT_EQ(d.t1_ms, 10.0F + 40.0F + 0.0F);  // both axes clamped
}

TEST(TrajectoryMap, MissingMapOrBadModeIsReported) {
  TrajectoryDurations d{1.0F, 2.0F, 3.0F};
  EXPECT_FALSE(lookup_trajectory(kSet, Gear::First, Gear::Second, ShiftKind::OverrunUpshift, DrivingMode::Sport,
                                 2000.0F, 0.0F, d));
  EXPECT_FALSE(lookup_trajectory(kSet, Gear::First, Gear::Second, ShiftKind::PowerUpshift, static_cast<DrivingMode>(7),
                                 2000.0F, 0.0F, d));
  EXPECT_FLOAT_EQ(d.t1_ms, 1.0F);  // untouched
  const TrajectoryMapSet empty{nullptr, 0U};
  EXPECT_FALSE(lookup_trajectory(empty, Gear::First, Gear::Second, ShiftKind::PowerUpshift, DrivingMode::Sport, 2000.0F,
                                 0.0F, d));
}

TEST(TrajectoryMap, NaNSpeedClampsToTheFirstBreakpoint) {
  EXPECT_FLOAT_EQ(get(DrivingMode::Comfort, __builtin_nanf("")).t1_ms, 100.0F);
}
