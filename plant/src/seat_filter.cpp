// Seat-rail transfer and 20 Hz evaluation low-pass, bilinear transform. See seat_filter.hpp.
#include "amtcal/plant/seat_filter.hpp"

#include <cmath>

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

/// y[k] = n0 x + z1; z1 = n1 x − d1 y + z2; z2 = n2 x − d2 y (d0 normalized to 1).
struct Biquad {
  double n0, n1, n2, d1, d2;
};

/// Tustin transform of (b1 s + b2)/(s² + a1 s + a2) with s = K(1 − z⁻¹)/(1 + z⁻¹), K pre-warped so
/// that the critical frequency ω0 maps exactly.
Biquad tustin(double b1, double b2, double a1, double a2, double w0_rad_s, double dt_s) {
  const double k = w0_rad_s / std::tan(0.5 * w0_rad_s * dt_s);
  const double d0 = k * k + a1 * k + a2;
  return Biquad{(b1 * k + b2) / d0, (2.0 * b2) / d0, (b2 - b1 * k) / d0, (2.0 * a2 - 2.0 * k * k) / d0,
                (k * k - a1 * k + a2) / d0};
}

Biquad seat_stage(const SeatFilterParams& p, double dt_s) {
  const double w = kTwoPi * p.seat_natural_frequency_Hz;
  const double z = p.seat_damping_ratio;
  return tustin(2.0 * z * w, w * w, 2.0 * z * w, w * w, w, dt_s);
}

Biquad lowpass_stage(const SeatFilterParams& p, double dt_s) {
  const double w = kTwoPi * p.lowpass_cutoff_Hz;
  return tustin(0.0, w * w, w / p.lowpass_quality, w * w, w, dt_s);
}

double advance(const Biquad& c, double& z1, double& z2, double x) {
  const double y = c.n0 * x + z1;
  z1 = c.n1 * x - c.d1 * y + z2;
  z2 = c.n2 * x - c.d2 * y;
  return y;
}

void settle(const Biquad& c, double& z1, double& z2, double x) {
  // Unit DC gain: y = x; the delays that reproduce it forever.
  z2 = c.n2 * x - c.d2 * x;
  z1 = x - c.n0 * x;
}

}  // namespace

LowpassState lowpass_steady_state(const SeatFilterParams& p, double input, double dt_s) {
  LowpassState s;
  settle(lowpass_stage(p, dt_s), s.z1, s.z2, input);
  return s;
}

double lowpass_step(const SeatFilterParams& p, LowpassState& state, double input, double dt_s) {
  return advance(lowpass_stage(p, dt_s), state.z1, state.z2, input);
}

SeatFilterState seat_filter_steady_state(const SeatFilterParams& p, double body_accel_m_s2, double dt_s) {
  SeatFilterState s;
  settle(seat_stage(p, dt_s), s.seat_z1, s.seat_z2, body_accel_m_s2);
  s.lowpass = lowpass_steady_state(p, body_accel_m_s2, dt_s);
  s.seat_accel_m_s2 = body_accel_m_s2;
  s.output_m_s2 = body_accel_m_s2;
  return s;
}

double seat_filter_step(const SeatFilterParams& p, SeatFilterState& state, double body_accel_m_s2, double dt_s) {
  state.seat_accel_m_s2 = advance(seat_stage(p, dt_s), state.seat_z1, state.seat_z2, body_accel_m_s2);
  state.output_m_s2 = lowpass_step(p, state.lowpass, state.seat_accel_m_s2, dt_s);
  return state.output_m_s2;
}

}  // namespace amtcal::plant
