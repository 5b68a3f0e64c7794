// Longitudinal acceleration from the transmission output shaft speed, as on the thesis's test
// bench ("derived from the measured output rotational speed", §6.2.2; Table 6.3):
//   a(t) = (r_wheel / i_final) * d(omega_out)/dt,
// then through the seat accelerometer's 20 Hz anti-aliasing low-pass: the plant's own stage
// (plant::lowpass_step, seat_filter.hpp: 2nd-order Butterworth, bilinear with pre-warping), so
// both acceleration sources see the same evaluation filter and differ only in where a comes from.
// d(omega)/dt is a central difference (time_derivative.hpp); the filter starts settled at the
// first sample's value, as the plant's seat filter starts settled at its initial acceleration.
#ifndef AMTCAL_CALIB_OUTPUT_SPEED_ACCELERATION_HPP
#define AMTCAL_CALIB_OUTPUT_SPEED_ACCELERATION_HPP

#include <vector>

namespace amtcal::calib {

/// Every sample period must lie within this fraction of the mean one: the discrete low-pass runs
/// at one sample period (a logged trace with timestamp jitter up to this is accepted).
inline constexpr double kOutputSpeedMaxSampleJitter = 0.05;

/// a in m/s^2 at every sample. output_speed_to_road_m_rad = r_wheel / i_final (m/rad), > 0.
/// Throws std::invalid_argument for fewer than 3 samples, a length mismatch, a factor that is
/// not positive, sampling that is not uniform (see above) or too slow for the 20 Hz low-pass
/// (the sample rate must exceed twice the cutoff).
std::vector<double> output_speed_acceleration_m_s2(const std::vector<double>& time_s,
                                                   const std::vector<double>& output_shaft_speed_rpm,
                                                   double output_speed_to_road_m_rad);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_OUTPUT_SPEED_ACCELERATION_HPP
