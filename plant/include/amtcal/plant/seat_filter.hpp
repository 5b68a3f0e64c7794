// Seat acceleration seen by the comfort criteria: the body's longitudinal acceleration through the
// seat-rail transfer (2nd order base excitation, f_n ≈ 12 Hz, ζ ≈ 0.4, SPEC §3.9; the thesis's MiL
// uses a Modelica driver-seat model [107] without giving it) and then the 20 Hz anti-aliasing
// low-pass of the seat accelerometer (thesis §4.1: "acceleration sensor installed in the passenger
// seat with a 20 Hz anti-aliasing low-pass filter"). Discrete: both stages are bilinear (Tustin) transforms with
// frequency pre-warping, advanced once per plant step with the body acceleration at the step's end.
#ifndef AMTCAL_PLANT_SEAT_FILTER_HPP
#define AMTCAL_PLANT_SEAT_FILTER_HPP

namespace amtcal::plant {

struct SeatFilterParams {
  double seat_natural_frequency_Hz = 12.0;       ///< SPEC §3.9
  double seat_damping_ratio = 0.4;               ///< SPEC §3.9
  double lowpass_cutoff_Hz = 20.0;               ///< thesis §4: 20 Hz anti-aliasing low-pass (−3 dB point)
  double lowpass_quality = 0.70710678118654752;  ///< Butterworth (assumed: the thesis gives the corner only)
};

/// The evaluation low-pass stage on its own (H_lp below, lowpass_cutoff_Hz and lowpass_quality of
/// the params): the accelerometer's 20 Hz anti-aliasing filter, shared with accelerations that do
/// not come through the seat (calib's output-speed acceleration source, docs/TRACE_FORMAT.md).
struct LowpassState {
  double z1 = 0.0, z2 = 0.0;  ///< transposed direct form II delays
};

/// Seat stage: H_seat(s) = (2ζω_n s + ω_n²)/(s² + 2ζω_n s + ω_n²) (seat mass on a spring-damper,
/// excited by the rail); evaluation stage: H_lp(s) = ω_c²/(s² + (ω_c/Q) s + ω_c²). Both unit DC gain.
struct SeatFilterState {
  double seat_z1 = 0.0, seat_z2 = 0.0;  ///< transposed direct form II delays, seat stage
  LowpassState lowpass;                 ///< low-pass stage
  double seat_accel_m_s2 = 0.0;         ///< seat-stage output (before the low-pass)
  double output_m_s2 = 0.0;             ///< filtered seat acceleration (what the criteria read)
};

/// State at rest with a constant input (both stages settled: outputs equal the input).
SeatFilterState seat_filter_steady_state(const SeatFilterParams& p, double body_accel_m_s2, double dt_s);

/// Advances both stages by one sample of period dt_s (keep dt fixed within a run, e.g. the 1 ms plant
/// step) and returns the filtered seat acceleration.
double seat_filter_step(const SeatFilterParams& p, SeatFilterState& state, double body_accel_m_s2, double dt_s);

/// The low-pass stage alone at rest with a constant input (its output equals the input).
LowpassState lowpass_steady_state(const SeatFilterParams& p, double input, double dt_s);

/// Advances the low-pass stage alone by one sample of period dt_s (fixed within a run) and returns its output.
double lowpass_step(const SeatFilterParams& p, LowpassState& state, double input, double dt_s);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SEAT_FILTER_HPP
