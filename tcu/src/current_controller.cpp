#include "amtcal/tcu/current_controller.hpp"

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/scalar.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {
namespace {
constexpr float kTwoPi = 2.0F * kPi;  // kPi: gear_ratios.hpp
constexpr float kHalfPi = 0.5F * kPi;

/// sin(phase) for phase in [0, 2 pi): folded to [-pi/2, pi/2] and a Taylor polynomial to
/// x^9 (error < 4e-6). Plain float arithmetic, so host, SiL and target give the same dither
/// and no libm sinf (with its double conversions) is linked on the microcontroller.
float dither_sine(float phase) {
  float x = phase - kPi;  // [-pi, pi); sin(phase) = -sin(x)
  if (x > kHalfPi) {
    x = kPi - x;
  } else if (x < -kHalfPi) {
    x = -kPi - x;
  } else {
    // already in [-pi/2, pi/2]
  }
  const float x2 = x * x;
  const float poly =
      x * (1.0F + (x2 * (-1.0F / 6.0F + (x2 * (1.0F / 120.0F + (x2 * (-1.0F / 5040.0F + (x2 / 362880.0F))))))));
  return -poly;
}
}  // namespace

void current_controller_init(CurrentControllerState& state) {
  pi_init(state.pi);
  state.dither_phase_rad = 0.0F;
  state.last_reference_A = 0.0F;
}

CurrentControllerOutput current_controller_step(CurrentControllerState& state, const CurrentControllerParams& params,
                                                float target_A, float measured_A, float battery_V) {
  const float target = clamp(finite_or(target_A, 0.0F), 0.0F, params.current_limit_A);
  // Dither (§3.4.3: f(t) = sin(omega_d t)), a phase accumulator wrapped once per step (f_d Ts < 1).
  state.dither_phase_rad += kTwoPi * params.dither_frequency_Hz * kStepTime_s;
  if (state.dither_phase_rad >= kTwoPi) {
    state.dither_phase_rad -= kTwoPi;
  }
  if (!is_finite(state.dither_phase_rad) || (state.dither_phase_rad < 0.0F)) {
    state.dither_phase_rad = 0.0F;
  }
  const float dither = (target > 0.0F) ? (params.dither_amplitude_A * dither_sine(state.dither_phase_rad)) : 0.0F;
  const float reference = target + dither;

  const float u_batt = (is_finite(battery_V) && (battery_V > params.battery_min_V)) ? battery_V : params.battery_min_V;
  const float feedforward_V = (params.resistance_ff_ohm * reference) +
                              (params.inductance_ff_H * (reference - state.last_reference_A) / kStepTime_s);
  state.last_reference_A = reference;

  // A non-finite current measurement opens the loop: feedforward only, integrator frozen.
  const bool measured_ok = is_finite(measured_A);
  const float error = measured_ok ? (reference - measured_A) : 0.0F;
  const PiParams pi{params.kp_V_A, params.ki_V_As, -u_batt, u_batt};
  const float voltage = pi_step(state.pi, pi, error, feedforward_V);
  const float duty = clamp(finite_or(voltage / u_batt, 0.0F), -1.0F, 1.0F);
  return CurrentControllerOutput{duty, finite_or(reference, 0.0F)};
}

}  // namespace tcu
}  // namespace amtcal
