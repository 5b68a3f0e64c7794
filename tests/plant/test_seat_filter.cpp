// Seat-rail transfer and 20 Hz evaluation low-pass: unit DC gain, −3 dB at 20 Hz, resonance of the
// 12 Hz / ζ 0.4 seat — measured by simulating sines through the discrete filter at 1 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "amtcal/plant/constants.hpp"
#include "amtcal/plant/seat_filter.hpp"

using namespace amtcal::plant;

namespace {
constexpr double kDt = 1e-3;

// Analytic continuous-time magnitudes (written here from the transfer functions).
double seat_gain(double f) {
  const std::complex<double> s(0.0, 2.0 * kPi * f);
  const double w = 2.0 * kPi * 12.0, z = 0.4;
  return std::abs((2.0 * z * w * s + w * w) / (s * s + 2.0 * z * w * s + w * w));
}
double lowpass_gain(double f) {
  const std::complex<double> s(0.0, 2.0 * kPi * f);
  const double w = 2.0 * kPi * 20.0, q = 1.0 / std::sqrt(2.0);
  return std::abs(w * w / (s * s + (w / q) * s + w * w));
}

struct Gains {
  double seat, total;
};

// Steady-state amplitude ratios of a sine of frequency f: 1 s to settle, then a least-squares fit of
// sin/cos over an integer number of periods.
Gains measure(double f) {
  const SeatFilterParams p;
  SeatFilterState st = seat_filter_steady_state(p, 0.0, kDt);
  const int settle = 1000;
  const int periods = static_cast<int>(std::ceil(0.5 * f));
  const int n = static_cast<int>(std::lround(periods / f / kDt));
  double ss = 0, sc = 0, ts = 0, tc = 0;
  for (int i = 0; i < settle + n; ++i) {
    const double t = i * kDt;
    const double u = std::sin(2.0 * kPi * f * t);
    const double y = seat_filter_step(p, st, u, kDt);
    if (i >= settle) {
      ss += st.seat_accel_m_s2 * std::sin(2.0 * kPi * f * t);
      sc += st.seat_accel_m_s2 * std::cos(2.0 * kPi * f * t);
      ts += y * std::sin(2.0 * kPi * f * t);
      tc += y * std::cos(2.0 * kPi * f * t);
    }
  }
  return Gains{2.0 / n * std::hypot(ss, sc), 2.0 / n * std::hypot(ts, tc)};
}
}  // namespace

TEST(SeatFilter, UnitDcGain) {
  const SeatFilterParams p;
  SeatFilterState st;
  double y = 0.0;
  for (int i = 0; i < 2000; ++i) {
    y = seat_filter_step(p, st, 1.0, kDt);
  }
  EXPECT_NEAR(y, 1.0, 1e-9);
  EXPECT_NEAR(st.seat_accel_m_s2, 1.0, 1e-9);
  // A settled state stays settled.
  SeatFilterState settled = seat_filter_steady_state(p, 2.5, kDt);
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(seat_filter_step(p, settled, 2.5, kDt), 2.5, 1e-12);
  }
}

TEST(SeatFilter, LowPassIsMinus3dBAt20Hz) {
  const Gains g = measure(20.0);
  EXPECT_NEAR(g.total / g.seat, 1.0 / std::sqrt(2.0), 0.003);
  // And it attenuates above: 40 dB/decade for the 2nd-order stage. The bilinear transform maps
  // the digital frequency f to the analogue tan-warped one (exact at the 20 Hz corner only), so at
  // 80 Hz it attenuates 4 % more than the analogue filter.
  const double w0 = 2.0 * kPi * 20.0;
  const double f_warped = w0 / std::tan(0.5 * w0 * kDt) * std::tan(kPi * 80.0 * kDt) / (2.0 * kPi);
  const Gains g80 = measure(80.0);
  EXPECT_NEAR(g80.total / g80.seat, lowpass_gain(f_warped), 0.005 * lowpass_gain(f_warped));
  EXPECT_NEAR(g80.total / g80.seat, lowpass_gain(80.0), 0.05 * lowpass_gain(80.0));
  EXPECT_LT(g80.total / g80.seat, 0.07);
}

TEST(SeatFilter, SeatResonanceNear12Hz) {
  // Base-excited spring-damper: peak at f_n·sqrt(sqrt(1 + 8ζ²) − 1)/(2ζ) = 10.7 Hz, |H| = 1.65.
  const double z = 0.4;
  const double f_peak = 12.0 * std::sqrt(std::sqrt(1.0 + 8.0 * z * z) - 1.0) / (2.0 * z);
  double best_f = 0.0, best = 0.0;
  for (double f = 6.0; f <= 16.0; f += 0.25) {
    const double g = measure(f).seat;
    EXPECT_NEAR(g, seat_gain(f), 0.01 * seat_gain(f)) << f;
    if (g > best) {
      best = g;
      best_f = f;
    }
  }
  EXPECT_NEAR(best_f, f_peak, 0.25);
  EXPECT_NEAR(best, seat_gain(f_peak), 0.01 * seat_gain(f_peak));
  EXPECT_GT(best, 1.5);
  // At f_n itself: sqrt(1 + (2ζ)²)/(2ζ).
  EXPECT_NEAR(measure(12.0).seat, std::sqrt(1.0 + 4.0 * z * z) / (2.0 * z), 0.005);
}

TEST(SeatFilter, WholeChainIsTheProductOfBothStages) {
  for (double f : {1.0, 5.0, 10.7, 15.0, 25.0}) {
    const double expected = seat_gain(f) * lowpass_gain(f);
    EXPECT_NEAR(measure(f).total, expected, 0.015 * expected) << f;
  }
}
