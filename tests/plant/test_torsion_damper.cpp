// Two-stage torsion damper (Fig. 2.29) with SPEC §3.9's values written out here.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/plant/torsion_damper.hpp"

using namespace amtcal::plant;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Local slope in N·m per degree by central differences.
double slope_Nm_deg(const TorsionDamperParams& p, double deg) {
  const double h = 0.01;
  return (torsion_damper_spring_torque_Nm(p, (deg + h) * kDeg) - torsion_damper_spring_torque_Nm(p, (deg - h) * kDeg)) /
         (2.0 * h);
}
}  // namespace

TEST(TorsionDamper, StageSlopesAndStopsAreThoseOfSpec) {
  const TorsionDamperParams p;
  // k1 = 0.2 N·m/° within ±2.5°, k2 = 18 N·m/° to +10° / −7°, then the stop.
  for (double deg : {-2.0, -1.0, 0.5, 2.0}) {
    EXPECT_NEAR(slope_Nm_deg(p, deg), 0.2, 1e-9) << deg;
  }
  for (double deg : {-6.5, -4.0, 3.0, 6.0, 9.5}) {
    EXPECT_NEAR(slope_Nm_deg(p, deg), 18.0, 1e-9) << deg;
  }
  for (double deg : {-8.0, 11.0}) {
    EXPECT_NEAR(slope_Nm_deg(p, deg), p.stop_stiffness_Nm_rad * kDeg, 1e-6 * p.stop_stiffness_Nm_rad) << deg;
    EXPECT_GT(slope_Nm_deg(p, deg), 50.0 * 18.0);
  }
  // Corner torques: 0.2·2.5 = 0.5 N·m; +0.5 + 18·7.5 = 135.5 N·m (above the engine's 130 N·m);
  // −0.5 − 18·4.5 = −81.5 N·m.
  EXPECT_NEAR(torsion_damper_spring_torque_Nm(p, 2.5 * kDeg), 0.5, 1e-12);
  EXPECT_NEAR(torsion_damper_spring_torque_Nm(p, -2.5 * kDeg), -0.5, 1e-12);
  EXPECT_NEAR(torsion_damper_spring_torque_Nm(p, 10.0 * kDeg), 135.5, 1e-9);
  EXPECT_NEAR(torsion_damper_spring_torque_Nm(p, -7.0 * kDeg), -81.5, 1e-9);
  EXPECT_EQ(torsion_damper_spring_torque_Nm(p, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(torsion_damper_torque_Nm(p, std::nan(""), 0.0)));
  EXPECT_TRUE(std::isnan(torsion_damper_torque_Nm(p, 0.0, std::nan(""))));
  // Continuous everywhere (no jumps at the corners).
  for (double deg : {-7.0, -2.5, 2.5, 10.0}) {
    EXPECT_NEAR(torsion_damper_spring_torque_Nm(p, (deg + 1e-9) * kDeg),
                torsion_damper_spring_torque_Nm(p, (deg - 1e-9) * kDeg), 1e-5);
  }
}

TEST(TorsionDamper, EnergyIsTheIntegralOfTheSpringTorque) {
  const TorsionDamperParams p;
  for (double deg : {-9.0, -5.0, -1.0, 1.5, 4.0, 10.5}) {
    const double h = 1e-6;
    const double dE =
        (torsion_damper_spring_energy_J(p, deg * kDeg + h) - torsion_damper_spring_energy_J(p, deg * kDeg - h)) /
        (2.0 * h);
    EXPECT_NEAR(dE, torsion_damper_spring_torque_Nm(p, deg * kDeg), 1e-5) << deg;
  }
  // Stage 1 by hand: ½ k1 θ².
  EXPECT_NEAR(torsion_damper_spring_energy_J(p, 2.0 * kDeg), 0.5 * (0.2 / kDeg) * std::pow(2.0 * kDeg, 2), 1e-12);
}

TEST(TorsionDamper, HysteresisRaisesTheLoadingCurveAndLowersTheUnloadingCurve) {
  const TorsionDamperParams p;
  // Loading (positive rate) above unloading by twice the friction torque: 2·0.3 in stage 1, 2·7 in stage 2.
  const double fast = 2.0;  // rad/s, well above the regularization scale
  for (double deg : {-1.5, 1.0}) {
    const double up = torsion_damper_torque_Nm(p, deg * kDeg, fast);
    const double down = torsion_damper_torque_Nm(p, deg * kDeg, -fast);
    EXPECT_NEAR(up - down, 2.0 * 0.3, 1e-6) << deg;
    EXPECT_GT(up, torsion_damper_spring_torque_Nm(p, deg * kDeg));
  }
  for (double deg : {-5.0, 6.0}) {
    const double up = torsion_damper_torque_Nm(p, deg * kDeg, fast);
    const double down = torsion_damper_torque_Nm(p, deg * kDeg, -fast);
    EXPECT_NEAR(up - down, 2.0 * 7.0, 1e-6) << deg;
  }
  // At rest no friction (smooth, so it stays an ODE right-hand side); friction always dissipates.
  EXPECT_EQ(torsion_damper_torque_Nm(p, 6.0 * kDeg, 0.0), torsion_damper_spring_torque_Nm(p, 6.0 * kDeg));
  for (double rate : {-3.0, -0.05, 0.01, 0.2, 5.0}) {
    const double friction =
        torsion_damper_torque_Nm(p, 4.0 * kDeg, rate) - torsion_damper_spring_torque_Nm(p, 4.0 * kDeg);
    EXPECT_GT(friction * rate, 0.0) << rate;
  }
}

TEST(TorsionDamper, CycleDissipatesTheFrictionLoopArea) {
  // θ = 6° + 2.5° sin(2π·10 Hz·t), entirely in stage 2: ∮T dθ = 4·T_h·A for Coulomb friction.
  const TorsionDamperParams p;
  const double amp = 2.5 * kDeg, w = 2.0 * 3.14159265358979323846 * 10.0;
  const int n = 20000;
  double work = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / (10.0 * n);
    const double theta = 6.0 * kDeg + amp * std::sin(w * t);
    const double rate = amp * w * std::cos(w * t);
    work += torsion_damper_torque_Nm(p, theta, rate) * rate / (10.0 * n);
  }
  const double coulomb = 4.0 * 7.0 * amp;
  EXPECT_LT(work, coulomb);
  EXPECT_GT(work, 0.95 * coulomb);
}
