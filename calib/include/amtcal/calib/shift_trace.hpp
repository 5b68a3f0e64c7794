// A recorded gear shift as columns sampled over time: what the shift-quality evaluator
// reads, whether it comes from SiL in memory or from a measured CSV log (docs/TRACE_FORMAT.md).
#ifndef AMTCAL_CALIB_SHIFT_TRACE_HPP
#define AMTCAL_CALIB_SHIFT_TRACE_HPP

#include <cstddef>
#include <vector>

namespace amtcal::calib {

struct ShiftTrace {
  // Required columns.
  std::vector<double> time_s;                        ///< strictly increasing
  std::vector<double> gear_position_mm;              ///< sleeve / shift rod position, sensor frame
  std::vector<double> sync_speed_difference_rad_s;   ///< delta omega of eq. 3.4 for the target gear's synchronizer
  std::vector<double> seat_accel_m_s2;               ///< longitudinal (seat) acceleration, low-passed (20 Hz)
  // Optional columns: empty when absent; the criteria that need them are then reported as unknown.
  std::vector<double> gear_position_ref_mm;          ///< TCU position reference (for e_NRMS, eq. 3.20)
  std::vector<double> sync_friction_torque_Nm;       ///< T_R of eq. 2.8 (for Wear, eq. 4.12)
  std::vector<double> engine_speed_rpm;              ///< n_e (engine speed drop)
  std::vector<double> input_shaft_speed_rpm;         ///< n1 (input speed drop)
  std::vector<double> sync_request;                  ///< 1 while the TCU requests synchronization (t_begin)

  std::size_t size() const { return time_s.size(); }
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SHIFT_TRACE_HPP
