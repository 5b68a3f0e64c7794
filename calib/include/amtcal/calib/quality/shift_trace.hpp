// A recorded gear shift as columns sampled over time: what the shift-quality evaluator
// reads, whether it comes from SiL in memory or from a measured CSV log (docs/TRACE_FORMAT.md).
#ifndef AMTCAL_CALIB_SHIFT_TRACE_HPP
#define AMTCAL_CALIB_SHIFT_TRACE_HPP

#include <array>
#include <cstddef>
#include <vector>

namespace amtcal::calib {

struct ShiftTrace {
  // Required columns.
  std::vector<double> time_s;                       ///< strictly increasing
  std::vector<double> gear_position_mm;             ///< sleeve / shift rod position, sensor frame
  std::vector<double> sync_speed_difference_rad_s;  ///< delta omega of eq. 3.4 for the target gear's synchronizer
  /// Longitudinal (seat) acceleration, low-passed (20 Hz). Required by the seat acceleration
  /// source (the default); a trace evaluated with the output-speed source may leave it empty.
  std::vector<double> seat_accel_m_s2;
  // Optional columns: empty when absent; the criteria that need them are then reported as unknown.
  std::vector<double> gear_position_ref_mm;     ///< TCU position reference (for e_NRMS, eq. 3.20)
  std::vector<double> sync_friction_torque_Nm;  ///< T_R of eq. 2.8 (for Wear, eq. 4.12)
  std::vector<double> engine_speed_rpm;         ///< n_e (engine speed drop)
  std::vector<double> input_shaft_speed_rpm;    ///< n1 (input speed drop)
  std::vector<double> sync_request;             ///< 1 while the TCU requests synchronization (t_begin)
  std::vector<double> output_shaft_speed_rpm;   ///< n2 (the output-speed acceleration source)

  std::size_t size() const { return time_s.size(); }
};

/// One column: its CSV name and unit (docs/TRACE_FORMAT.md "Columns"; MDF4 channels carry the
/// unit) and whether every trace must have it.
struct ShiftTraceColumn {
  const char* name;
  std::vector<double> ShiftTrace::*member;
  bool required;
  const char* unit;
};

/// Every column, in the order the CSV writer emits them: for code that treats all columns alike
/// (reading, writing, validating, reserving, cropping), so a new column is added here once.
/// seat_accel_m_s2 is listed as optional: which acceleration column is needed depends on the
/// evaluation's acceleration source (shift_quality.hpp).
inline constexpr std::array<ShiftTraceColumn, 10> kShiftTraceColumns{{
    {"time_s", &ShiftTrace::time_s, true, "s"},
    {"gear_position_mm", &ShiftTrace::gear_position_mm, true, "mm"},
    {"sync_speed_difference_rad_s", &ShiftTrace::sync_speed_difference_rad_s, true, "rad/s"},
    {"seat_accel_m_s2", &ShiftTrace::seat_accel_m_s2, false, "m/s²"},
    {"gear_position_ref_mm", &ShiftTrace::gear_position_ref_mm, false, "mm"},
    {"sync_friction_torque_Nm", &ShiftTrace::sync_friction_torque_Nm, false, "N·m"},
    {"engine_speed_rpm", &ShiftTrace::engine_speed_rpm, false, "1/min"},
    {"input_shaft_speed_rpm", &ShiftTrace::input_shaft_speed_rpm, false, "1/min"},
    {"sync_request", &ShiftTrace::sync_request, false, "0/1"},
    {"output_shaft_speed_rpm", &ShiftTrace::output_shaft_speed_rpm, false, "1/min"},
}};

/// The samples from `first` on, every column (an empty optional column stays empty).
inline ShiftTrace shift_trace_from(const ShiftTrace& trace, std::size_t first) {
  ShiftTrace tail;
  for (const ShiftTraceColumn& c : kShiftTraceColumns) {
    const std::vector<double>& v = trace.*c.member;
    if (first < v.size()) tail.*c.member = std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(first), v.end());
  }
  return tail;
}

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SHIFT_TRACE_HPP
