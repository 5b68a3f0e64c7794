#include "amtcal/tcu/trajectory_map.hpp"

#include "amtcal/tcu/lookup_table.hpp"

namespace amtcal {
namespace tcu {
namespace {

TrajectoryDurations blend(const TrajectoryDurations& a, const TrajectoryDurations& b, float f) {
  return TrajectoryDurations{lerp(a.t1_ms, b.t1_ms, f), lerp(a.t2_ms, b.t2_ms, f), lerp(a.t3_ms, b.t3_ms, f)};
}

}  // namespace

bool lookup_trajectory(const TrajectoryMapSet& set, Gear from, Gear to, ShiftKind kind, DrivingMode mode,
                       float shift_speed_rpm, float input_torque_Nm, TrajectoryDurations& out) {
  const uint32_t m = static_cast<uint32_t>(mode);
  if (m >= kDrivingModeCount) {
    return false;
  }
  for (uint32_t k = 0U; k < set.count; ++k) {
    const TrajectoryMap& map = set.maps[k];
    if ((map.gear_from != from) || (map.gear_to != to) || (map.kind != kind) || (map.x_count < 2U) ||
        (map.y_count < 1U)) {
      continue;
    }
    const AxisPosition px = locate_in(map.x_shift_speed_rpm, map.x_count, shift_speed_rpm);
    const AxisPosition py =
        (map.y_count >= 2U) ? locate_in(map.y_input_torque_Nm, map.y_count, input_torque_Nm) : AxisPosition{0U, 0.0F};
    const uint32_t y_next = (map.y_count >= 2U) ? (py.index + 1U) : py.index;
    // Flat index ((mode * y_count) + iy) * x_count + ix of the two rows' left cells.
    const uint32_t cell0 = (((m * map.y_count) + py.index) * map.x_count) + px.index;
    const uint32_t cell1 = (((m * map.y_count) + y_next) * map.x_count) + px.index;
    const TrajectoryDurations low = blend(map.values[cell0], map.values[cell0 + 1U], px.fraction);
    const TrajectoryDurations high = blend(map.values[cell1], map.values[cell1 + 1U], px.fraction);
    out = blend(low, high, py.fraction);
    return true;
  }
  return false;
}

TrajectoryDurations shift_trajectory_durations(const TrajectoryMapSet* set, const TrajectoryParams& defaults, Gear from,
                                               Gear to, ShiftKind kind, DrivingMode mode, float shift_speed_rpm,
                                               float input_torque_Nm, bool& from_map) {
  TrajectoryDurations d = durations_of(defaults);
  from_map = (set != nullptr) && lookup_trajectory(*set, from, to, kind, mode, shift_speed_rpm, input_torque_Nm, d);
  if (!from_map) {
    d = durations_of(defaults);
  }
  return d;
}

}  // namespace tcu
}  // namespace amtcal
