// Evaluator against closed-form answers on synthetic traces (SPEC §5, thesis eq. 4.5-4.12, 3.20).
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/calib/quality/shift_quality.hpp"
#include "shift_trace_builder.hpp"

using amtcal::calib::evaluate_shift;
using amtcal::calib::ShiftCriteria;
using amtcal::test::kPi;
using amtcal::test::SyntheticShift;

namespace {
// Interpolated crossings on a 0.1 ms grid: instants are exact up to rounding for linear
// signals; 1 µs is far below anything a criterion cares about.
constexpr double kTimeTol_ms = 1e-3;
}  // namespace

TEST(ShiftQuality, PhasesAndTsynOfAPiecewiseLinearShift) {
  const SyntheticShift s;
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  EXPECT_NEAR(c.t_begin_s * 1e3, s.t_request_s * 1e3, kTimeTol_ms);
  EXPECT_NEAR(c.t1_ms, (s.t2_begin() - s.t_request_s) * 1e3, kTimeTol_ms);
  EXPECT_NEAR(c.t2_ms, (s.t3_begin() - s.t2_begin()) * 1e3, kTimeTol_ms);
  EXPECT_NEAR(c.t3_ms, (s.t_end() - s.t3_begin()) * 1e3, kTimeTol_ms);
  EXPECT_NEAR(c.tsyn_ms, c.t1_ms + c.t2_ms + c.t3_ms, 1e-9);  // eq. 4.11
  EXPECT_EQ(c.k_sign, -1);
}

TEST(ShiftQuality, ConstantAccelerationGivesDEqualToAOverTsyn) {
  SyntheticShift s;
  s.a0_m_s2 = 1.5;
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  const double tsyn_s = c.tsyn_ms * 1e-3;
  // eq. 4.5 with a = const: (1/tsyn) * ((1/tsyn) * a^4 * tsyn)^(1/4) = a / tsyn.
  EXPECT_NEAR(c.D_m_s3, 1.5 / tsyn_s, 1e-9);
  EXPECT_NEAR(c.apos_m_s2, 1.5, 1e-12);
  EXPECT_NEAR(c.jpos_m_s3, 0.0, 1e-9);
  EXPECT_NEAR(c.jneg_m_s3, 0.0, 1e-9);
}

TEST(ShiftQuality, SineSquaredBurstsGiveAnalyticPeakJerkAndDiscomfort) {
  SyntheticShift s;
  s.burst2_m_s2 = 2.0;  // A
  s.burst3_m_s2 = 1.2;  // B
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  const double l2 = s.t3_begin() - s.t2_begin(), l3 = s.t_end() - s.t3_begin();
  const double tsyn = s.t_end() - s.t_request_s;
  // a = A sin^2(pi u / L): peak A, steepest slope A pi / L (at u = L/4, before the peak),
  // integral of a^4 = A^4 L * 35/128 (mean of sin^8).
  EXPECT_NEAR(c.apos_m_s2, 2.0, 2.0 * 1e-5);
  EXPECT_NEAR(c.jpos_m_s3, 2.0 * kPi / l2, 2.0 * kPi / l2 * 1e-4);
  EXPECT_NEAR(c.jneg_m_s3, -1.2 * kPi / l3, 1.2 * kPi / l3 * 1e-4);
  const double integral = (std::pow(2.0, 4) * l2 + std::pow(1.2, 4) * l3) * 35.0 / 128.0;
  const double d_expected = std::pow(integral / tsyn, 0.25) / tsyn;
  EXPECT_NEAR(c.D_m_s3, d_expected, d_expected * 1e-5);
}

TEST(ShiftQuality, WearIsTheFrictionWorkOverT2) {
  const SyntheticShift s;
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  ASSERT_TRUE(c.wear_J.has_value());
  // |dw| falls linearly from dw0 over sync_s; t2 ends at |dw| = 1 rad/s, i.e. after L.
  const double dw0 = std::abs(s.dw0_rad_s), L = s.t3_begin() - s.t2_begin();
  const double expected = s.friction_torque_Nm * dw0 * (L - L * L / (2.0 * s.sync_s));
  EXPECT_NEAR(*c.wear_J, expected, expected * 1e-6);
}

TEST(ShiftQuality, TrackingErrorIsNormalizedByTheReferenceRange) {
  const SyntheticShift s;
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  // Constant 0.05 mm offset; the reference spans 20.05 .. x(t_end) + 0.05 = 26.85 mm (eq. 3.20).
  EXPECT_NEAR(*c.e_rms_mm, 0.05, 1e-9);
  EXPECT_NEAR(*c.e_max_mm, 0.05, 1e-9);
  EXPECT_NEAR(*c.e_nrms_pct, 100.0 * 0.05 / 6.8, 1e-3);
}

TEST(ShiftQuality, SpeedDropsOverTheShift) {
  const SyntheticShift s;
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  const double frac = std::min(1.0, (s.t_end() - s.t_request_s) / 0.3);
  EXPECT_NEAR(*c.engine_speed_drop_rpm, 700.0 * frac, 0.01);
  EXPECT_NEAR(*c.input_speed_drop_rpm, 720.0 * frac, 0.01);
}

TEST(ShiftQuality, DownshiftReversesTheSignsOfAposJposAndJneg) {
  SyntheticShift s;
  s.dw0_rad_s = 40.0;  // K = +1
  s.burst2_m_s2 = 2.0;
  s.burst3_m_s2 = 1.2;
  const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  const double l2 = s.t3_begin() - s.t2_begin(), l3 = s.t_end() - s.t3_begin();
  EXPECT_EQ(c.k_sign, 1);
  EXPECT_NEAR(c.apos_m_s2, -2.0, 2e-5);
  EXPECT_NEAR(c.jpos_m_s3, -2.0 * kPi / l2, 2.0 * kPi / l2 * 1e-4);
  EXPECT_NEAR(c.jneg_m_s3, 1.2 * kPi / l3, 1.2 * kPi / l3 * 1e-4);
}

TEST(ShiftQuality, DurationsOutsideTheOptimizerBoxAreMeasured) {
  // The thesis's real-time test used t1 200, t2 500, t3 400 ms; short ones must work too.
  for (const auto& [r1, s2, r3] : {std::tuple{0.03, 0.02, 0.03}, std::tuple{0.2, 0.5, 0.4}}) {
    SyntheticShift s;
    s.ramp1_s = r1;
    s.sync_s = s2;
    s.ramp3_s = r3;
    const ShiftCriteria c = evaluate_shift(s.build(), SyntheticShift::settings());
    ASSERT_TRUE(c.shift_ok) << c.failure;
    EXPECT_NEAR(c.tsyn_ms, (s.t_end() - s.t_request_s) * 1e3, kTimeTol_ms);
    EXPECT_NEAR(c.t2_ms, (s.t3_begin() - s.t2_begin()) * 1e3, kTimeTol_ms);
  }
}

TEST(ShiftQuality, LeavingNeutralDefinesTBeginWithoutARequestColumn) {
  const SyntheticShift s;
  amtcal::calib::ShiftTrace tr = s.build();
  tr.sync_request.clear();
  const ShiftCriteria c = evaluate_shift(tr, SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  // 0.2 mm of the 3.2 mm ramp.
  EXPECT_NEAR(c.t_begin_s, s.t_request_s + s.ramp1_s * 0.2 / 3.2, 1e-6);
}

TEST(ShiftQuality, IncompleteShiftsAreReportedNotGuessed) {
  SyntheticShift s;
  amtcal::calib::ShiftTrace tr = s.build();
  for (double& x : tr.gear_position_mm) x = std::min(x, 22.0);  // blocked before the sync point
  ShiftCriteria c = evaluate_shift(tr, SyntheticShift::settings());
  EXPECT_FALSE(c.shift_ok);
  EXPECT_NE(c.failure.find("synchronization position"), std::string::npos);

  tr = s.build();
  for (double& w : tr.sync_speed_difference_rad_s) w = -40.0;  // never synchronizes
  c = evaluate_shift(tr, SyntheticShift::settings());
  EXPECT_FALSE(c.shift_ok);
  EXPECT_NE(c.failure.find("never synchronized"), std::string::npos);
}

TEST(ShiftQuality, MalformedTracesAreRejected) {
  const SyntheticShift s;
  amtcal::calib::ShiftTrace tr = s.build();
  tr.seat_accel_m_s2.pop_back();
  EXPECT_THROW(evaluate_shift(tr, SyntheticShift::settings()), std::invalid_argument);
  tr = s.build();
  tr.time_s[10] = tr.time_s[9];
  EXPECT_THROW(evaluate_shift(tr, SyntheticShift::settings()), std::invalid_argument);
}

TEST(ShiftQuality, ResidualSpeedDifferenceWhereTheSleeveMeetsTheDogs) {
  // After the synchronization (delta omega 0 at dw_start + sync_s = 295 ms) drag turns it away at
  // 100 rad/s^2 until the sleeve reaches the dogs at 25.2 mm (half of the 23.2 -> 27.2 mm ramp, at
  // hold_end + ramp3 / 2 = 345 ms), where the engaged gear forces it to zero: the dogs meet
  // 100 * 0.05 = 5 rad/s, read from the last sample before the contact (0.1 ms grid).
  const SyntheticShift s;
  amtcal::calib::ShiftTrace tr = s.build();
  const double released_s = s.dw_start() + s.sync_s;
  const double contact_s = s.hold_end() + 0.5 * s.ramp3_s;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double t = tr.time_s[i];
    if (t > released_s && tr.gear_position_mm[i] < 25.2) tr.sync_speed_difference_rad_s[i] = 100.0 * (t - released_s);
  }
  amtcal::calib::EvaluationSettings settings = SyntheticShift::settings();
  const ShiftCriteria without = evaluate_shift(tr, settings);
  ASSERT_TRUE(without.shift_ok) << without.failure;
  EXPECT_FALSE(without.dw_at_engagement_rad_s.has_value());  // no dog contact position: not evaluated
  settings.dog_contact_position_mm = 25.2;
  const ShiftCriteria c = evaluate_shift(tr, settings);
  ASSERT_TRUE(c.shift_ok) << c.failure;
  ASSERT_TRUE(c.dw_at_engagement_rad_s.has_value());
  EXPECT_NEAR(*c.dw_at_engagement_rad_s, 100.0 * (contact_s - released_s), 100.0 * 2.0 * s.dt_s);
  // Above the limit the shift is not ok, and the failure names the value and the setting.
  settings.max_dw_at_engagement_rad_s = 4.0;
  const ShiftCriteria over = evaluate_shift(tr, settings);
  EXPECT_FALSE(over.shift_ok);
  EXPECT_NE(over.failure.find("max_dw_at_engagement_rad_s"), std::string::npos) << over.failure;
  EXPECT_NE(over.failure.find("4.99 rad/s"), std::string::npos) << over.failure;
  // A dog contact beyond the end window is never reached before t_end: reported, not guessed.
  settings.max_dw_at_engagement_rad_s = 8.0;
  settings.dog_contact_position_mm = 27.1;
  EXPECT_FALSE(evaluate_shift(tr, settings).shift_ok);
}
