// Engine torque map, SPEC §3.9 values (the thesis gives none). See engine_map.hpp.
#include "amtcal/plant/engine_map.hpp"

#include <algorithm>
#include <cmath>

namespace amtcal::plant {

double engine_full_load_torque_Nm(const EngineParams& p, double speed_rad_s) {
  const auto& n = p.full_load_speed_rpm;
  const auto& t = p.full_load_torque_Nm;
  const double rpm = speed_rad_s / kRadPerSecPerRpm;
  if (std::isnan(rpm)) {
    return rpm;  // NaN in, NaN out
  }
  if (rpm <= n.front()) {
    return t.front();
  }
  if (rpm >= n.back()) {
    return t.back();
  }
  // Bounded: at most kFullLoadPoints − 1 segments.
  std::size_t i = 0;
  while (i + 2 < n.size() && rpm > n[i + 1]) {
    ++i;
  }
  const double fraction = (rpm - n[i]) / (n[i + 1] - n[i]);
  return t[i] + (t[i + 1] - t[i]) * fraction;
}

double engine_drag_torque_Nm(const EngineParams& p, double speed_rad_s) {
  const double n_krpm = std::abs(speed_rad_s) / kRadPerSecPerRpm / 1000.0;
  const double magnitude = p.drag_c0_Nm + p.drag_c1_Nm * n_krpm + p.drag_c2_Nm * n_krpm * n_krpm;
  // Smooth sign: the drag opposes the rotation and vanishes continuously at standstill.
  return -magnitude * std::tanh(speed_rad_s / p.drag_sign_speed_rad_s);
}

namespace {
double fuel_span_Nm(const EngineParams& p, double speed_rad_s) {
  return engine_full_load_torque_Nm(p, speed_rad_s) - engine_drag_torque_Nm(p, speed_rad_s);
}
}  // namespace

double idle_governor_fraction(const EngineParams& p, double speed_rad_s) {
  const double idle_rad_s = p.idle_speed_rpm * kRadPerSecPerRpm;
  // Drag compensation makes the unloaded engine settle exactly at idle speed (no droop at no load).
  const double demand_Nm =
      -engine_drag_torque_Nm(p, speed_rad_s) + p.idle_governor_gain_Nm_s_rad * (idle_rad_s - speed_rad_s);
  return std::clamp(demand_Nm / fuel_span_Nm(p, speed_rad_s), 0.0, 1.0);
}

double idle_governor_torque_Nm(const EngineParams& p, double speed_rad_s) {
  return idle_governor_fraction(p, speed_rad_s) * fuel_span_Nm(p, speed_rad_s);
}

double engine_speed_cutoff_factor(const EngineParams& p, double speed_rad_s) {
  const double rpm = speed_rad_s / kRadPerSecPerRpm;
  return std::clamp((p.cutoff_end_rpm - rpm) / (p.cutoff_end_rpm - p.cutoff_start_rpm), 0.0, 1.0);
}

double engine_torque_Nm(const EngineParams& p, double accelerator_pct, double speed_rad_s) {
  if (std::isnan(accelerator_pct)) {
    return accelerator_pct;  // NaN in, NaN out: the plant's input checks must see it
  }
  const double pedal = std::clamp(accelerator_pct / 100.0, 0.0, 1.0);
  const double fuel =
      std::max(pedal, idle_governor_fraction(p, speed_rad_s)) * engine_speed_cutoff_factor(p, speed_rad_s);
  return engine_drag_torque_Nm(p, speed_rad_s) + fuel * fuel_span_Nm(p, speed_rad_s);
}

}  // namespace amtcal::plant
