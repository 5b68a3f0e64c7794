// Calibration maps of the synchronizer trajectory (SPEC §7): for one gear pair and shift
// kind, the durations (t1, t2, t3) per driving mode over shift speed (and optionally input
// torque), interpolated linearly between breakpoints and clamped beyond them.
//
// The tables are constant data: generated from map CSV files at build time
// (cmake/AmtcalTcuTables.cmake, cmake/generators) or, in SiL on the host, loaded at run time.
#ifndef AMTCAL_TCU_TRAJECTORY_MAP_HPP
#define AMTCAL_TCU_TRAJECTORY_MAP_HPP

#include <cstdint>

#include "amtcal/tcu/position_trajectory.hpp"
#include "amtcal/tcu/shift_kind.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

struct TrajectoryDurations {
  float t1_ms;  ///< pre-synchronization: neutral -> synchronization position
  float t2_ms;  ///< synchronization: speed difference to zero
  float t3_ms;  ///< post-synchronization: synchronization -> end position
};

/// The default durations a calibration's trajectory carries.
constexpr TrajectoryDurations durations_of(const TrajectoryParams& p) {
  return TrajectoryDurations{p.t1_ms, p.t2_ms, p.t3_ms};
}

/// A view of constant tables. values holds kDrivingModeCount * y_count * x_count entries,
/// index ((mode * y_count) + iy) * x_count + ix. y_count == 1 makes it a curve over x only.
struct TrajectoryMap {
  Gear gear_from;
  Gear gear_to;
  ShiftKind kind;
  uint32_t x_count;
  const float* x_shift_speed_rpm;  ///< input shaft speed when the shift starts, strictly increasing
  uint32_t y_count;
  const float* y_input_torque_Nm;  ///< strictly increasing (ignored when y_count == 1)
  const TrajectoryDurations* values;
};

struct TrajectoryMapSet {
  const TrajectoryMap* maps;
  uint32_t count;
};

/// The durations for one shift, or false when the set holds no map for it (the caller then
/// uses its calibrated default trajectory).
bool lookup_trajectory(const TrajectoryMapSet& set, Gear from, Gear to, ShiftKind kind, DrivingMode mode,
                       float shift_speed_rpm, float input_torque_Nm, TrajectoryDurations& out);

/// The (t1, t2, t3) of one shift as every path through the TCU resolves them (tcu_step, the SiL
/// bench): the map cell of the shift, or the calibration's default durations when the set (null:
/// none) holds no map for it; from_map says which.
TrajectoryDurations shift_trajectory_durations(const TrajectoryMapSet* set, const TrajectoryParams& defaults, Gear from,
                                               Gear to, ShiftKind kind, DrivingMode mode, float shift_speed_rpm,
                                               float input_torque_Nm, bool& from_map);

/// The maps compiled into this TCU build (generated source; see cmake/AmtcalTcuTables.cmake).
/// Constant data with external linkage, so its address is a constant expression (a
/// constexpr TcuCalibration can point at it and live in flash).
/// (The check below misreads a declaration: the generated definition is a constant initializer.)
extern const TrajectoryMapSet kCompiledTrajectoryMaps;  // NOLINT(bugprone-dynamic-static-initializers)
const TrajectoryMapSet& compiled_trajectory_maps();

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_TRAJECTORY_MAP_HPP
