// Trajectory map files (docs/MAP_FORMAT.md): what calibration campaigns write, what the TCU
// build compiles in (cmake/generators) and what SiL loads at run time (host side only).
#ifndef AMTCAL_CALIB_MAP_CSV_HPP
#define AMTCAL_CALIB_MAP_CSV_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/tcu/trajectory_map.hpp"

namespace amtcal::calib {

struct TrajectoryCell {
  double t1_ms = 0.0, t2_ms = 0.0, t3_ms = 0.0;
  std::vector<double> criteria;  ///< aligned with TrajectoryMapFile::criteria_columns
};

struct TrajectoryMapFile {
  std::string name;
  int gear_from = 0;  ///< 1..5
  int gear_to = 0;
  tcu::ShiftKind kind = tcu::ShiftKind::None;
  std::vector<double> x_shift_speed_rpm;  ///< breakpoints, strictly increasing, >= 2
  std::vector<double> y_input_torque_Nm;  ///< empty for a curve over shift speed only
  std::string source, created, tool_version;
  std::vector<std::string> criteria_columns;  ///< subset of tsyn_ms, D_m_s3, jpos_m_s3, apos_m_s2, jneg_m_s3, wear_J
  /// ((mode * y_count) + iy) * x_count + ix, mode in tcu::DrivingMode order.
  std::vector<TrajectoryCell> cells;

  std::size_t x_count() const { return x_shift_speed_rpm.size(); }
  std::size_t y_count() const { return y_input_torque_Nm.empty() ? 1 : y_input_torque_Nm.size(); }
  TrajectoryCell& at(tcu::DrivingMode mode, std::size_t iy, std::size_t ix);
  const TrajectoryCell& at(tcu::DrivingMode mode, std::size_t iy, std::size_t ix) const;
};

/// Throws InputError (file:line:column: field: reason) on anything the format forbids.
TrajectoryMapFile parse_map_csv(const std::string& text, const std::string& name);
TrajectoryMapFile read_map_csv(const std::filesystem::path& path);

/// The CSV text of a map (numbers round-trip exactly); write it with write_file_atomically.
std::string format_map_csv(const TrajectoryMapFile& map);

/// "power_upshift", "overrun_upshift", "power_downshift", "overrun_downshift" (the shift_kind key).
std::string shift_kind_name(tcu::ShiftKind kind);

/// Maps in ASAM DCM 2.0 (INCA, CANape): per map and mode one KENNLINIE (or KENNFELD with
/// torque) for each of t1, t2, t3, named <map name>_<mode>_<t1|t2|t3>_ms.
std::string format_dcm(const std::vector<TrajectoryMapFile>& maps);

/// Map files turned into the TCU's table view, owning the float storage (host-side SiL).
class LoadedTrajectoryMaps {
 public:
  explicit LoadedTrajectoryMaps(const std::vector<TrajectoryMapFile>& files);
  LoadedTrajectoryMaps(const LoadedTrajectoryMaps&) = delete;
  LoadedTrajectoryMaps& operator=(const LoadedTrajectoryMaps&) = delete;
  const tcu::TrajectoryMapSet& set() const { return set_; }

 private:
  struct Storage {
    std::vector<float> x, y;
    std::vector<tcu::TrajectoryDurations> values;
  };
  std::vector<Storage> storage_;
  std::vector<tcu::TrajectoryMap> maps_;
  tcu::TrajectoryMapSet set_{nullptr, 0U};
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_MAP_CSV_HPP
