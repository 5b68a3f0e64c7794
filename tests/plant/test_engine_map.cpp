// Engine map against SPEC §3.9's full-load points and drag polynomial, idle speed (thesis §6.2.2).
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/plant/engine_map.hpp"

using namespace amtcal::plant;

namespace {
double rad_s(double rpm) { return rpm * 3.14159265358979323846 / 30.0; }
double spec_drag_Nm(double rpm) {
  const double n = rpm / 1000.0;
  return -(9.0 + 3.0 * n + 0.25 * n * n);
}
}  // namespace

TEST(EngineMap, FullLoadCurveHitsTheSpecPointsExactly) {
  const EngineParams p;
  const double rpm[] = {800, 1500, 2500, 3500, 4250, 5000, 6200};
  const double torque[] = {90, 108, 118, 124, 130, 127, 118.6};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(engine_full_load_torque_Nm(p, rad_s(rpm[i])), torque[i], 1e-9) << rpm[i];
    EXPECT_NEAR(engine_torque_Nm(p, 100.0, rad_s(rpm[i])), torque[i], 1e-9) << rpm[i];
  }
  // Between points: linear.
  EXPECT_NEAR(engine_full_load_torque_Nm(p, rad_s(2000.0)), 113.0, 1e-9);
  // 77 kW rated power at 6200 1/min (Table A.5).
  EXPECT_NEAR(engine_full_load_torque_Nm(p, rad_s(6200.0)) * rad_s(6200.0), 77000.0, 100.0);
}

TEST(EngineMap, ReleasedPedalGivesTheDragPolynomialBelowZero) {
  const EngineParams p;
  for (double rpm : {800.0, 1650.0, 3000.0, 6000.0}) {
    EXPECT_NEAR(engine_drag_torque_Nm(p, rad_s(rpm)), spec_drag_Nm(rpm), 1e-9) << rpm;
    EXPECT_NEAR(engine_torque_Nm(p, 0.0, rad_s(rpm)), spec_drag_Nm(rpm), 1e-9) << rpm;
    EXPECT_LT(engine_torque_Nm(p, 0.0, rad_s(rpm)), 0.0) << rpm;
  }
  // Drag opposes the rotation and vanishes at standstill.
  EXPECT_EQ(engine_drag_torque_Nm(p, 0.0), 0.0);
  EXPECT_GT(engine_drag_torque_Nm(p, -rad_s(1000.0)), 0.0);
}

TEST(EngineMap, TorqueIsMonotoneInTheAccelerator) {
  const EngineParams p;
  for (double rpm : {700.0, 1000.0, 1650.0, 2500.0, 4000.0, 6200.0}) {
    double previous = -1e9;
    for (int pct = 0; pct <= 100; pct += 5) {
      const double t = engine_torque_Nm(p, pct, rad_s(rpm));
      EXPECT_GE(t, previous) << rpm << " " << pct;
      previous = t;
    }
    EXPECT_GT(engine_torque_Nm(p, 100.0, rad_s(rpm)), engine_torque_Nm(p, 0.0, rad_s(rpm)) + 50.0);
  }
  // Part load lies between drag and full load (50 %: half-way).
  const double w = rad_s(2500.0);
  EXPECT_NEAR(engine_torque_Nm(p, 50.0, w), 0.5 * (spec_drag_Nm(2500.0) + 118.0), 1e-9);
  // Out-of-range pedal clamps.
  EXPECT_EQ(engine_torque_Nm(p, 150.0, w), engine_torque_Nm(p, 100.0, w));
  EXPECT_EQ(engine_torque_Nm(p, -20.0, w), engine_torque_Nm(p, 0.0, w));
  // NaN in, NaN out (a plausible torque would hide the bad input from the plant's checks).
  EXPECT_TRUE(std::isnan(engine_torque_Nm(p, std::nan(""), w)));
  EXPECT_TRUE(std::isnan(engine_torque_Nm(p, 50.0, std::nan(""))));
  EXPECT_TRUE(std::isnan(engine_full_load_torque_Nm(p, std::nan(""))));
}

TEST(EngineMap, IdleGovernorHoldsAbout600PerMinute) {
  const EngineParams p;
  // Unloaded engine at 0 % pedal: net torque zero at idle, accelerating below, decelerating above.
  EXPECT_NEAR(engine_torque_Nm(p, 0.0, rad_s(600.0)), 0.0, 1e-9);
  EXPECT_GT(engine_torque_Nm(p, 0.0, rad_s(550.0)), 0.0);
  EXPECT_LT(engine_torque_Nm(p, 0.0, rad_s(650.0)), 0.0);
  // Droop: gain·Δω below idle.
  EXPECT_NEAR(engine_torque_Nm(p, 0.0, rad_s(500.0)), p.idle_governor_gain_Nm_s_rad * rad_s(100.0), 1e-9);
  EXPECT_NEAR(idle_governor_torque_Nm(p, rad_s(500.0)), -spec_drag_Nm(500.0) + 2.0 * rad_s(100.0), 1e-9);
  EXPECT_EQ(idle_governor_torque_Nm(p, rad_s(1000.0)), 0.0);
}

TEST(EngineMap, MaximumSpeedCutsTheFuel) {
  const EngineParams p;
  EXPECT_NEAR(engine_torque_Nm(p, 100.0, rad_s(6600.0)), spec_drag_Nm(6600.0), 1e-9);
  EXPECT_NEAR(engine_torque_Nm(p, 100.0, rad_s(6400.0)), 0.5 * (spec_drag_Nm(6400.0) + 118.6), 1e-9);
  EXPECT_NEAR(engine_torque_Nm(p, 100.0, rad_s(6250.0)), 118.6, 1e-9);
}
