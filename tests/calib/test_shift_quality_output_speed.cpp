// The output-speed acceleration source (thesis §6.2.2, Table 6.3: the bench derives a from the
// measured output shaft speed): a = (r_wheel / i_final) * d(omega_out)/dt through the seat
// accelerometer's 20 Hz second-order Butterworth, against closed-form answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "amtcal/calib/quality/output_speed_acceleration.hpp"
#include "amtcal/calib/quality/shift_quality.hpp"
#include "shift_trace_builder.hpp"

using amtcal::calib::AccelerationSource;
using amtcal::calib::evaluate_shift;
using amtcal::calib::EvaluationSettings;
using amtcal::calib::output_speed_acceleration_m_s2;
using amtcal::calib::ShiftCriteria;
using amtcal::calib::ShiftTrace;
using amtcal::test::kPi;
using amtcal::test::SyntheticShift;

namespace {

// The Lupo's tyre radius over its final drive (SPEC §3.9, Table A.1), written out here: m/rad.
constexpr double kFactor_m_rad = 0.271 / (60.0 / 18.0);
constexpr double kRpmPerRadS = 30.0 / kPi;
constexpr double kCutoff_Hz = 20.0;

// |H(j 2 pi f)| of the 2nd-order Butterworth low-pass with its corner at 20 Hz.
double butterworth_gain(double f_Hz) { return 1.0 / std::sqrt(1.0 + std::pow(f_Hz / kCutoff_Hz, 4)); }

std::vector<double> times(double dt_s, double end_s) {
  std::vector<double> t;
  for (long i = 0; static_cast<double>(i) * dt_s <= end_s + 1e-12; ++i) t.push_back(static_cast<double>(i) * dt_s);
  return t;
}

// Amplitude of the f-component of y over [from, to) by least squares (integer number of periods).
double amplitude(const std::vector<double>& t, const std::vector<double>& y, double f, double from, double to) {
  double s = 0.0, c = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] >= to) continue;
    s += y[i] * std::sin(2.0 * kPi * f * t[i]);
    c += y[i] * std::cos(2.0 * kPi * f * t[i]);
    ++n;
  }
  return 2.0 / n * std::hypot(s, c);
}

EvaluationSettings output_speed_settings() {
  EvaluationSettings s = SyntheticShift::settings();
  s.acceleration_source = AccelerationSource::OutputSpeed;
  s.output_speed_to_road_m_rad = kFactor_m_rad;
  return s;
}

}  // namespace

TEST(ShiftQualityOutputSpeed, ConstantAngularAccelerationGivesFactorTimesAlphaAfterTheFilterSettles) {
  // omega_out constant, then from 0.1 s rising at alpha: a steps from 0 to factor * alpha.
  const double alpha_rad_s2 = 50.0, w0_rad_s = 200.0, t_step_s = 0.1;
  const std::vector<double> t = times(1e-3, 0.6);
  std::vector<double> n_rpm;
  for (double ti : t) n_rpm.push_back((w0_rad_s + alpha_rad_s2 * std::max(0.0, ti - t_step_s)) * kRpmPerRadS);
  const std::vector<double> a = output_speed_acceleration_m_s2(t, n_rpm, kFactor_m_rad);
  const double expected = kFactor_m_rad * alpha_rad_s2;  // 4.065 m/s^2
  double peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_step_s - 1e-9) {
      EXPECT_NEAR(a[i], 0.0, 1e-12) << t[i];
    }
    // 2nd-order Butterworth: settles with time constant 1/(zeta w_c) = 8 ms; 200 ms is 25 of them.
    if (t[i] >= t_step_s + 0.2) {
      EXPECT_NEAR(a[i], expected, 1e-6 * expected) << t[i];
    }
    peak = std::max(peak, a[i]);
  }
  // Its step response overshoots by exp(-pi zeta / sqrt(1 - zeta^2)) = exp(-pi) = 4.3 %.
  EXPECT_NEAR(peak / expected, 1.0 + std::exp(-kPi), 0.003);
}

TEST(ShiftQualityOutputSpeed, SineBurstInOmegaGivesTheAnalyticAmplitudeTimesTheFilterGain) {
  // omega = w0 + W sin(2 pi f t) for 30 periods: a = factor W 2 pi f cos(2 pi f t), scaled by
  // |H(f)|. Sampled at T = 1 ms two known discretization effects join it: the central
  // difference's gain sin(2 pi f T) / (2 pi f T) and the bilinear transform's frequency warping,
  // exact at the 20 Hz corner (pre-warped): the digital f acts as f_c tan(pi f T) / tan(pi f_c T).
  const double w0_rad_s = 300.0, W_rad_s = 2.0, T_s = 1e-3;
  for (double f : {5.0, 10.0, 20.0, 40.0}) {
    const double t0 = 0.05, burst_s = 30.0 / f;
    const std::vector<double> t = times(T_s, t0 + burst_s + 0.1);
    std::vector<double> n_rpm;
    for (double ti : t) {
      const bool in = ti > t0 && ti < t0 + burst_s;
      n_rpm.push_back((w0_rad_s + (in ? W_rad_s * std::sin(2.0 * kPi * f * (ti - t0)) : 0.0)) * kRpmPerRadS);
    }
    const std::vector<double> a = output_speed_acceleration_m_s2(t, n_rpm, kFactor_m_rad);
    const double unfiltered = kFactor_m_rad * W_rad_s * 2.0 * kPi * f;
    const double wT = 2.0 * kPi * f * T_s;
    const double f_warped = kCutoff_Hz * std::tan(kPi * f * T_s) / std::tan(kPi * kCutoff_Hz * T_s);
    const double expected = unfiltered * std::sin(wT) / wT * butterworth_gain(f_warped);
    // Fit over whole periods from the 10th on (the filter has settled).
    const double measured = amplitude(t, a, f, t0 + 10.0 / f, t0 + 29.0 / f);
    EXPECT_NEAR(measured, expected, 0.002 * expected) << f << " Hz";
    // Within 2 % of the continuous-time answer up to twice the corner.
    EXPECT_NEAR(measured, unfiltered * butterworth_gain(f), 0.02 * unfiltered * butterworth_gain(f)) << f << " Hz";
  }
  // At the corner the gain is 1/sqrt(2): the same -3 dB point as the seat accelerometer.
  EXPECT_NEAR(butterworth_gain(20.0), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(ShiftQualityOutputSpeed, CriteriaOfAConstantAndASinusoidalOutputAcceleration) {
  SyntheticShift s;  // 0.1 ms samples
  ShiftTrace tr = s.build();
  // Constant alpha over the whole trace: a = factor alpha everywhere (the filter starts settled),
  // so D = a / tsyn (eq. 4.5), apos = a, jpos = jneg = 0, as with a constant seat acceleration.
  const double alpha_rad_s2 = 40.0;
  for (double ti : tr.time_s) tr.output_shaft_speed_rpm.push_back((250.0 + alpha_rad_s2 * ti) * kRpmPerRadS);
  ShiftCriteria c = evaluate_shift(tr, output_speed_settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  EXPECT_EQ(c.acceleration_source, AccelerationSource::OutputSpeed);
  const double a = kFactor_m_rad * alpha_rad_s2;
  EXPECT_NEAR(c.D_m_s3, a / (c.tsyn_ms * 1e-3), 1e-9 * a / (c.tsyn_ms * 1e-3));
  EXPECT_NEAR(c.apos_m_s2, a, 1e-9 * a);
  EXPECT_NEAR(c.jpos_m_s3, 0.0, 1e-6);
  EXPECT_NEAR(c.jneg_m_s3, 0.0, 1e-6);
  // The seat column (zero here) is not what was read.
  EXPECT_EQ(evaluate_shift(tr, SyntheticShift::settings()).apos_m_s2, 0.0);

  // A 20 Hz oscillation of omega: apos is its filtered amplitude, jpos that times 2 pi f.
  const double f = 20.0, W = 1.5;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    tr.output_shaft_speed_rpm[i] = (250.0 + W * std::sin(2.0 * kPi * f * tr.time_s[i])) * kRpmPerRadS;
  }
  c = evaluate_shift(tr, output_speed_settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  const double amp = kFactor_m_rad * W * 2.0 * kPi * f * butterworth_gain(f);
  EXPECT_NEAR(c.apos_m_s2, amp, 0.005 * amp);  // upshift: apos is the positive peak
  EXPECT_NEAR(c.jpos_m_s3, amp * 2.0 * kPi * f, 0.01 * amp * 2.0 * kPi * f);
  EXPECT_NEAR(c.jneg_m_s3, -amp * 2.0 * kPi * f, 0.01 * amp * 2.0 * kPi * f);
}

TEST(ShiftQualityOutputSpeed, SeatStaysTheDefaultAndIgnoresTheOutputSpeed) {
  SyntheticShift s;
  s.burst2_m_s2 = 2.0;
  s.burst3_m_s2 = 1.0;
  const ShiftTrace plain = s.build();
  ShiftTrace with_speed = plain;
  for (double ti : with_speed.time_s) with_speed.output_shaft_speed_rpm.push_back(1000.0 + 5000.0 * ti);
  EXPECT_EQ(EvaluationSettings{}.acceleration_source, AccelerationSource::Seat);
  EvaluationSettings st = SyntheticShift::settings();
  st.output_speed_to_road_m_rad = kFactor_m_rad;  // a factor alone does not switch the source
  const ShiftCriteria a = evaluate_shift(plain, SyntheticShift::settings());
  const ShiftCriteria b = evaluate_shift(with_speed, st);
  ASSERT_TRUE(a.shift_ok && b.shift_ok);
  EXPECT_EQ(b.acceleration_source, AccelerationSource::Seat);
  EXPECT_EQ(a.D_m_s3, b.D_m_s3);
  EXPECT_EQ(a.apos_m_s2, b.apos_m_s2);
  EXPECT_EQ(a.jpos_m_s3, b.jpos_m_s3);
  EXPECT_EQ(a.jneg_m_s3, b.jneg_m_s3);
  EXPECT_EQ(a.tsyn_ms, b.tsyn_ms);
}

TEST(ShiftQualityOutputSpeed, MissingColumnFactorOrUniformSamplingIsAClearError) {
  const SyntheticShift s;
  ShiftTrace tr = s.build();
  const auto message = [](const ShiftTrace& trace, const EvaluationSettings& st) -> std::string {
    try {
      (void)evaluate_shift(trace, st);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(tr, output_speed_settings()).find("output_shaft_speed_rpm is missing"), std::string::npos);
  for (double ti : tr.time_s) tr.output_shaft_speed_rpm.push_back(1000.0 + ti);
  EvaluationSettings no_factor = output_speed_settings();
  no_factor.output_speed_to_road_m_rad.reset();
  EXPECT_NE(message(tr, no_factor).find("output_speed_to_road_m_rad"), std::string::npos);
  EvaluationSettings negative = output_speed_settings();
  negative.output_speed_to_road_m_rad = -0.08;
  EXPECT_NE(message(tr, negative).find("must be a positive"), std::string::npos);
  ShiftTrace jitter = tr;
  jitter.time_s[500] += 0.3 * s.dt_s;
  EXPECT_NE(message(jitter, output_speed_settings()).find("not uniformly sampled at sample 500"), std::string::npos);
  // The seat source needs its own column.
  ShiftTrace no_seat = tr;
  no_seat.seat_accel_m_s2.clear();
  EXPECT_NE(message(no_seat, SyntheticShift::settings()).find("seat_accel_m_s2 is missing"), std::string::npos);
  EXPECT_TRUE(evaluate_shift(no_seat, output_speed_settings()).shift_ok);
  // Too slow for the 20 Hz low-pass: 30 ms samples.
  const std::vector<double> slow_t{0.0, 0.03, 0.06, 0.09};
  EXPECT_THROW((void)output_speed_acceleration_m_s2(slow_t, {1, 2, 3, 4}, kFactor_m_rad), std::invalid_argument);
}
