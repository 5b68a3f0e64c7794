#include "amtcal/calib/quality/output_speed_acceleration.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "amtcal/calib/quality/time_derivative.hpp"
#include "amtcal/plant/engine_map.hpp"
#include "amtcal/plant/seat_filter.hpp"

namespace amtcal::calib {
namespace {

/// The mean sample period, after checking that every period is close to it.
double uniform_sample_period_s(const std::vector<double>& t) {
  const double mean = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    if (!(std::abs(dt - mean) <= kOutputSpeedMaxSampleJitter * mean)) {
      throw std::invalid_argument("output-speed acceleration: time_s is not uniformly sampled at sample " +
                                  std::to_string(i) + " (period " + std::to_string(dt) + " s, mean " +
                                  std::to_string(mean) + " s); the 20 Hz low-pass needs a fixed sample time");
    }
  }
  return mean;
}

}  // namespace

std::vector<double> output_speed_acceleration_m_s2(const std::vector<double>& time_s,
                                                   const std::vector<double>& output_shaft_speed_rpm,
                                                   double output_speed_to_road_m_rad) {
  if (time_s.size() < 3) throw std::invalid_argument("output-speed acceleration: fewer than 3 samples");
  if (output_shaft_speed_rpm.size() != time_s.size()) {
    throw std::invalid_argument("output-speed acceleration: output_shaft_speed_rpm has " +
                                std::to_string(output_shaft_speed_rpm.size()) + " samples, time_s has " +
                                std::to_string(time_s.size()));
  }
  if (!(output_speed_to_road_m_rad > 0.0) || !std::isfinite(output_speed_to_road_m_rad)) {
    throw std::invalid_argument("output_speed_to_road_m_rad must be a positive number of m/rad");
  }
  const plant::SeatFilterParams lowpass;  // the seat accelerometer's stage: 20 Hz, Butterworth
  const double dt_s = uniform_sample_period_s(time_s);
  if (!(dt_s < 0.5 / lowpass.lowpass_cutoff_Hz)) {
    throw std::invalid_argument("output-speed acceleration: sample period " + std::to_string(dt_s) +
                                " s is too long for the 20 Hz low-pass (the sample rate must exceed 40 Hz)");
  }
  std::vector<double> a = time_derivative(time_s, output_shaft_speed_rpm);
  for (double& x : a) x *= plant::kRadPerSecPerRpm * output_speed_to_road_m_rad;
  plant::LowpassState state = plant::lowpass_steady_state(lowpass, a.front(), dt_s);
  for (double& x : a) x = plant::lowpass_step(lowpass, state, x, dt_s);
  return a;
}

}  // namespace amtcal::calib
