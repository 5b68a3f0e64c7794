// Crankshaft compliance (the crankshaft as a spring-damper between split inertias): the
// driveline equations against the two-mass torque balances written out here, the mode
// frequency against sqrt(k (1/J_c + 1/J_f)) and the documented 300-600 Hz band, and the rigid
// engine when the compliance is switched off.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/plant/constants.hpp"
#include "amtcal/plant/driveline.hpp"

using namespace amtcal::plant;

namespace {

DrivelineState running_at(double speed_rad_s) {
  DrivelineState x;
  x.engine_speed_rad_s = speed_rad_s;
  x.flywheel_speed_rad_s = speed_rad_s;
  x.disc_speed_rad_s = speed_rad_s;
  x.input_speed_rad_s = speed_rad_s;
  return x;
}
}  // namespace

TEST(Crankshaft, FreeTwoMassModeFollowsTheSpringAndTheSplitInertias) {
  DrivelineParams p;
  p.losses_enabled = false;  // undamped: the pure spring-mass mode
  DrivelineModes m;
  m.clutch = ClutchMode::Slipping;
  DrivelineInputs u;
  u.clutch_capacity_Nm = 0.0;  // flywheel free
  u.engine_torque_Nm = 0.0;
  DrivelineState x = running_at(170.0);
  x.crank_twist_rad = 1e-3;
  const DrivelineState d = driveline_derivative(p, m, x, u);
  const double k = p.crankshaft_stiffness_Nm_rad;
  const double j_c = p.crank_inertia_kg_m2;
  const double j_f = p.engine.inertia_kg_m2 - p.crank_inertia_kg_m2;
  EXPECT_NEAR(d.engine_speed_rad_s, -k * x.crank_twist_rad / j_c, 1e-9);
  EXPECT_NEAR(d.flywheel_speed_rad_s, k * x.crank_twist_rad / j_f, 1e-9);
  EXPECT_DOUBLE_EQ(d.crank_twist_rad, 0.0);  // equal speeds
  // theta'' = -omega_n^2 theta
  const double omega_n_sq = -(d.engine_speed_rad_s - d.flywheel_speed_rad_s) / x.crank_twist_rad;
  EXPECT_NEAR(omega_n_sq, k * (1.0 / j_c + 1.0 / j_f), 1e-6 * omega_n_sq);
  const double f_hz = std::sqrt(omega_n_sq) / (2.0 * kPi);
  EXPECT_GT(f_hz, 300.0);  // first crank torsional mode of small four-cylinder engines
  EXPECT_LT(f_hz, 600.0);
  EXPECT_GT(f_hz, 30.0 * 10.0);  // far above the shuffle band (2-10 Hz)
}

TEST(Crankshaft, DampedSpringDrivesTheStuckFlywheelAndDisc) {
  DrivelineParams p;
  DrivelineModes m;
  m.clutch = ClutchMode::Stuck;
  DrivelineInputs u;
  u.engine_torque_Nm = 80.0;
  DrivelineState x = running_at(170.0);
  x.crank_twist_rad = 4e-4;
  x.engine_speed_rad_s = 170.5;  // crank faster than the flywheel: damper torque adds
  const double k = p.crankshaft_stiffness_Nm_rad;
  const double t_cs = k * x.crank_twist_rad + p.damping_time_s * k * 0.5;
  EXPECT_NEAR(crankshaft_torque_Nm(p, x), t_cs, 1e-9);
  const DrivelineState d = driveline_derivative(p, m, x, u);
  const double j_f = p.engine.inertia_kg_m2 - p.crank_inertia_kg_m2;
  const double a = (t_cs - damper_torque_Nm(p, x)) / (j_f + p.clutch_disc_inertia_kg_m2);
  EXPECT_NEAR(d.flywheel_speed_rad_s, a, 1e-9);
  EXPECT_NEAR(d.disc_speed_rad_s, a, 1e-9);
  EXPECT_NEAR(d.engine_speed_rad_s, (u.engine_torque_Nm - t_cs) / p.crank_inertia_kg_m2, 1e-9);
  EXPECT_NEAR(d.crank_twist_rad, 0.5, 1e-12);
  // The clutch carries the crank torque minus what accelerates the flywheel.
  EXPECT_NEAR(clutch_stick_torque_Nm(p, x, u), t_cs - j_f * a, 1e-9);
}

TEST(Crankshaft, WithoutComplianceEngineAndFlywheelAreOneInertia) {
  DrivelineParams p;
  p.crankshaft_compliance = false;
  DrivelineModes m;
  m.clutch = ClutchMode::Stuck;
  DrivelineInputs u;
  u.engine_torque_Nm = 80.0;
  const DrivelineState x = running_at(170.0);
  const DrivelineState d = driveline_derivative(p, m, x, u);
  const double a =
      (u.engine_torque_Nm - damper_torque_Nm(p, x)) / (p.engine.inertia_kg_m2 + p.clutch_disc_inertia_kg_m2);
  EXPECT_NEAR(d.engine_speed_rad_s, a, 1e-9);
  EXPECT_NEAR(d.flywheel_speed_rad_s, a, 1e-9);
  EXPECT_DOUBLE_EQ(d.crank_twist_rad, 0.0);
  EXPECT_DOUBLE_EQ(crankshaft_torque_Nm(p, x), 0.0);
  EXPECT_NEAR(clutch_stick_torque_Nm(p, x, u), u.engine_torque_Nm - p.engine.inertia_kg_m2 * a, 1e-9);
}
