// Trajectory of Fig. 3.1 / Fig. 3.7 at the 1 ms step.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "amtcal/tcu/position_trajectory.hpp"

namespace {
using namespace amtcal::tcu;

/// The references of `steps` steps from neutral; speed_diff(k) is the delta omega measured in step
/// k (whose reference is r[k], at t = k + 1 ms).
std::vector<TrajectoryPoint> run(const TrajectoryParams& p, float direction, int steps,
                                 const std::function<float(int)>& speed_diff) {
  TrajectoryState st{};
  trajectory_init(st);
  trajectory_start(st, direction, p.neutral_mm);
  std::vector<TrajectoryPoint> out;
  for (int k = 0; k < steps; ++k) {
    out.push_back(trajectory_step(st, p, speed_diff(k)));
  }
  return out;
}

std::vector<TrajectoryPoint> run(const TrajectoryParams& p, float direction, int steps, float speed_diff) {
  return run(p, direction, steps, [speed_diff](int) { return speed_diff; });
}

}  // namespace

TEST(PositionTrajectory, PhasesPositionsAndTimesOfFig31) {
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 100.0F, 120.0F, 80.0F, 1.0F, 3.0F};
  const std::vector<TrajectoryPoint> r = run(p, 1.0F, 400, -30.0F);
  // r[k] is the reference at t = (k + 1) ms.
  EXPECT_EQ(r[0].phase, TrajectoryPhase::PreSync);
  EXPECT_NEAR(r[99].position_mm, 23.0F, 1e-4F);  // t = t1: sync position
  EXPECT_EQ(r[100].phase, TrajectoryPhase::Sync);
  EXPECT_NEAR(r[150].position_mm, 23.0F, 1e-6F);
  EXPECT_EQ(r[220].phase, TrajectoryPhase::PostSync);
  EXPECT_NEAR(r[299].position_mm, 30.0F, 1e-4F);  // t = t1 + t2 + t3: end position
  EXPECT_EQ(r[300].phase, TrajectoryPhase::Done);
  EXPECT_NEAR(r[399].position_mm, 30.0F, 1e-6F);
  // Minimum-jerk midpoint and peak velocity 1.875 * span / T.
  EXPECT_NEAR(r[49].position_mm, 21.5F, 1e-4F);
  EXPECT_NEAR(r[49].velocity_mm_s, 1.875F * 3.0F / 0.1F, 0.01F);
}

TEST(PositionTrajectory, SmoothMonotonicAndVelocityConsistent) {
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 75.0F, 90.0F, 75.0F, 1.0F, 3.0F};
  const std::vector<TrajectoryPoint> r = run(p, 1.0F, 300, 0.0F);
  for (size_t k = 1; k < r.size(); ++k) {
    EXPECT_GE(r[k].position_mm, r[k - 1].position_mm - 1e-5F);
    // Central finite difference of position = reported velocity (mm/s).
    if (k + 1 < r.size()) {
      const float fd = (r[k + 1].position_mm - r[k - 1].position_mm) / 0.002F;
      EXPECT_NEAR(r[k].velocity_mm_s, fd, 0.6F) << k;
    }
    // No velocity steps: acceleration bounded by the quintic's 5.77 span / T^2.
    EXPECT_LE(std::fabs(r[k].velocity_mm_s - r[k - 1].velocity_mm_s) / 0.001F, 5.78F * 7.0F / (0.075F * 0.075F) + 1.0F);
  }
}

TEST(PositionTrajectory, SpeedDifferenceRampOfFig37) {
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 100.0F, 100.0F, 100.0F, 1.0F, 3.0F};
  // Measured delta omega changes in phase 1; the ramp must start from the value at t1.
  const std::vector<TrajectoryPoint> r =
      run(p, 1.0F, 300, [](int k) { return -30.0F + 0.01F * static_cast<float>(k); });
  const float start = -30.0F + 0.01F * 100.0F;  // measured when phase 2 began (k = 100)
  EXPECT_NEAR(r[100].speed_diff_rad_s, start * (1.0F - 1.0F / 100.0F), 1e-4F);
  EXPECT_NEAR(r[149].speed_diff_rad_s, start * 0.5F, 1e-4F);
  EXPECT_NEAR(r[199].speed_diff_rad_s, 0.0F, 1e-4F);
  EXPECT_EQ(r[50].speed_diff_rad_s, 0.0F);  // no speed reference outside phase 2
}

TEST(PositionTrajectory, DurationsOutsideTheOptimizationWindow) {
  // Fig. 3.33's bench test: t1 200, t2 500, t3 400 ms.
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 200.0F, 500.0F, 400.0F, 1.0F, 3.0F};
  const std::vector<TrajectoryPoint> r = run(p, -1.0F, 1200, 25.0F);
  EXPECT_NEAR(r[199].position_mm, 17.0F, 1e-4F);  // direction -1: towards 1st/3rd/5th/R
  EXPECT_EQ(r[650].phase, TrajectoryPhase::Sync);
  EXPECT_NEAR(r[1099].position_mm, 10.0F, 1e-4F);
  EXPECT_EQ(r[1100].phase, TrajectoryPhase::Done);
}

TEST(PositionTrajectory, IdleUntilStartedAndDurationsClamped) {
  TrajectoryState st{};
  trajectory_init(st);
  const TrajectoryParams bad{20.0F, 3.0F, 10.0F, -5.0F, std::nanf(""), 1e9F, std::nanf(""), -1e9F};
  EXPECT_EQ(trajectory_step(st, bad, 0.0F).phase, TrajectoryPhase::Idle);
  trajectory_start(st, 1.0F, 20.0F);
  const TrajectoryPoint p = trajectory_step(st, bad, 0.0F);
  EXPECT_TRUE(std::isfinite(p.position_mm));
  EXPECT_TRUE(std::isfinite(p.velocity_mm_s));
}

TEST(PositionTrajectory, Phase2EndsOnceSynchronizedForTheHoldTime) {
  // t1 100, t2 120, t3 80 ms; delta omega falls from -30 rad/s to 0 at t = 150 ms and stays there.
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 100.0F, 120.0F, 80.0F, 1.0F, 3.0F};
  const std::vector<TrajectoryPoint> r = run(p, 1.0F, 400, [](int k) {
    const float t_ms = static_cast<float>(k + 1);  // the measurement of the step at t
    return (t_ms < 150.0F) ? -30.0F * (150.0F - t_ms) / 50.0F : 0.0F;
  });
  // |delta omega| < 1 rad/s from t = 149 ms (-0.6 rad/s) on: steps 149, 150, 151 are the three
  // synchronized steps of phase 2, so phase 3 begins at t = 152 ms (r[151]), not at t1 + t2 = 220.
  EXPECT_EQ(r[150].phase, TrajectoryPhase::Sync);
  EXPECT_EQ(r[151].phase, TrajectoryPhase::PostSync);
  // Phase 3 is the t3 quintic from the sync position, started at t = 151 ms.
  EXPECT_NEAR(r[190].position_mm, 26.5F, 1e-4F);  // t = 151 + 40: midpoint of 23 -> 30 mm
  EXPECT_NEAR(r[230].position_mm, 30.0F, 1e-4F);  // t = 151 + 80
  EXPECT_EQ(r[231].phase, TrajectoryPhase::Done);
}

TEST(PositionTrajectory, ASpeedDifferenceThatLeavesTheBandRestartsTheHold) {
  // Below the threshold for two steps at a time, then above it: never synchronized long enough,
  // so phase 2 lasts its whole t2.
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 100.0F, 120.0F, 80.0F, 1.0F, 3.0F};
  const std::vector<TrajectoryPoint> r = run(p, 1.0F, 400, [](int k) { return (k % 3 == 2) ? 2.0F : 0.5F; });
  EXPECT_EQ(r[219].phase, TrajectoryPhase::Sync);  // t = 220 = t1 + t2
  EXPECT_EQ(r[220].phase, TrajectoryPhase::PostSync);
  EXPECT_NEAR(r[299].position_mm, 30.0F, 1e-4F);
}

TEST(PositionTrajectory, NoSynchronizationBeforeThePhaseNoEarlyEnd) {
  // A speed difference already zero during phase 1 is counted only from phase 2 on: phase 2
  // lasts at least the hold time.
  const TrajectoryParams p{20.0F, 3.0F, 10.0F, 100.0F, 120.0F, 80.0F, 1.0F, 5.0F};
  const std::vector<TrajectoryPoint> r = run(p, 1.0F, 300, 0.0F);
  EXPECT_EQ(r[99].phase, TrajectoryPhase::PreSync);
  for (int k = 100; k < 105; ++k) EXPECT_EQ(r[static_cast<size_t>(k)].phase, TrajectoryPhase::Sync) << k;
  EXPECT_EQ(r[105].phase, TrajectoryPhase::PostSync);
}
