// The trajectory durations every reader, CLI and job accepts: the TCU's own range
// (tcu::kTrajectoryMinDuration_ms .. kTrajectoryMaxDuration_ms), as doubles. A duration outside
// it is an input error wherever it is read, never clamped.
#ifndef AMTCAL_CALIB_TRAJECTORY_DURATION_RANGE_HPP
#define AMTCAL_CALIB_TRAJECTORY_DURATION_RANGE_HPP

#include <string>

#include "amtcal/tcu/position_trajectory.hpp"

namespace amtcal::calib {

inline constexpr double kMinTrajectoryDuration_ms = static_cast<double>(tcu::kTrajectoryMinDuration_ms);
inline constexpr double kMaxTrajectoryDuration_ms = static_cast<double>(tcu::kTrajectoryMaxDuration_ms);

constexpr bool is_trajectory_duration(double t_ms) {
  return t_ms >= kMinTrajectoryDuration_ms && t_ms <= kMaxTrajectoryDuration_ms;
}

/// "trajectory durations must lie in [1, 2000] ms"
inline std::string trajectory_duration_range_error() {
  return "trajectory durations must lie in [" + std::to_string(static_cast<int>(kMinTrajectoryDuration_ms)) + ", " +
         std::to_string(static_cast<int>(kMaxTrajectoryDuration_ms)) + "] ms";
}

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TRAJECTORY_DURATION_RANGE_HPP
