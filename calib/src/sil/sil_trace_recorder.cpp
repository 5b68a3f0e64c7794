#include "amtcal/calib/sil/sil_trace_recorder.hpp"

#include <algorithm>
#include <stdexcept>

#include "amtcal/calib/formats/trace_csv.hpp"
#include "amtcal/calib/formats/trace_mdf4.hpp"

namespace amtcal::calib {
namespace {

using Extractor = double (*)(const SilSample&);

struct Signal {
  const char* name;
  const char* unit;  ///< the unit the name ends in, spelled out for MDF4 channels
  Extractor get;
};

// The extra signals, in CSV column order. Units are in the names.
const Signal kSignals[] = {
    {"gear_position_sensor_mm", "mm", [](const SilSample& s) { return s.sensors->gear_position_mm; }},
    {"sync_stage", "", [](const SilSample& s) { return static_cast<double>(s.truth->active_sync_stage); }},
    {"engaged_gear", "", [](const SilSample& s) { return static_cast<double>(s.truth->engaged_gear); }},
    {"trajectory_phase", "", [](const SilSample& s) { return static_cast<double>(s.actuator->phase); }},
    {"pcv1_current_A", "A", [](const SilSample& s) { return s.truth->pcv1_current_A; }},
    {"pcv2_current_A", "A", [](const SilSample& s) { return s.truth->pcv2_current_A; }},
    {"pcv1_current_target_A", "A",
     [](const SilSample& s) { return static_cast<double>(s.actuator->pcv1_current_target_A); }},
    {"pcv2_current_target_A", "A",
     [](const SilSample& s) { return static_cast<double>(s.actuator->pcv2_current_target_A); }},
    {"pcv1_duty", "", [](const SilSample& s) { return static_cast<double>(s.actuator->pcv1_duty); }},
    {"pcv2_duty", "", [](const SilSample& s) { return static_cast<double>(s.actuator->pcv2_duty); }},
    {"clutch_valve_duty", "", [](const SilSample& s) { return static_cast<double>(s.actuator->clutch_valve_duty); }},
    {"pcv1_pressure_bar", "bar", [](const SilSample& s) { return s.truth->pcv1_pressure_bar; }},
    {"pcv2_pressure_bar", "bar", [](const SilSample& s) { return s.truth->pcv2_pressure_bar; }},
    {"accumulator_pressure_bar", "bar", [](const SilSample& s) { return s.truth->accumulator_pressure_bar; }},
    {"shift_force_N", "N", [](const SilSample& s) { return s.truth->shift_force_N; }},
    {"clutch_position_mm", "mm", [](const SilSample& s) { return s.truth->clutch_position_mm; }},
    {"clutch_pressure_bar", "bar", [](const SilSample& s) { return s.truth->clutch_pressure_bar; }},
    {"clutch_valve_current_A", "A", [](const SilSample& s) { return s.truth->clutch_valve_current_A; }},
    {"engine_torque_Nm", "N·m", [](const SilSample& s) { return s.truth->engine_torque_Nm; }},
    {"vehicle_speed_m_s", "m/s", [](const SilSample& s) { return s.truth->vehicle_speed_m_s; }},
    {"vehicle_accel_m_s2", "m/s²", [](const SilSample& s) { return s.truth->vehicle_accel_m_s2; }},
    {"gate_position_mm", "mm", [](const SilSample& s) { return s.truth->gate_position_mm; }},
};
constexpr std::size_t kSignalCount = sizeof(kSignals) / sizeof(kSignals[0]);

}  // namespace

const std::vector<std::string>& TraceRecorder::available_signals() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Signal& s : kSignals) v.emplace_back(s.name);
    return v;
  }();
  return names;
}

std::vector<std::string> TraceRecorder::parse_signal_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text + ",") {
    if (ch != ',') {
      cur += ch;
      continue;
    }
    const auto b = cur.find_first_not_of(" \t");
    const auto e = cur.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(cur.substr(b, e - b + 1));
    cur.clear();
  }
  return out;
}

TraceRecorder::TraceRecorder(const std::vector<std::string>& extra_signals) {
  std::vector<bool> selected(kSignalCount, false);
  for (const std::string& name : extra_signals) {
    // An evaluator column (e.g. output_shaft_speed_rpm, an extra signal before it became one) is
    // always recorded: asking for it is not an error.
    if (std::any_of(kShiftTraceColumns.begin(), kShiftTraceColumns.end(),
                    [&name](const ShiftTraceColumn& c) { return name == c.name; })) {
      continue;
    }
    if (name == "all") {
      std::fill(selected.begin(), selected.end(), true);
      continue;
    }
    const auto& names = available_signals();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::invalid_argument("unknown trace signal '" + name + "'");
    selected[static_cast<std::size_t>(it - names.begin())] = true;
  }
  // Column order is the table's, whatever order the caller listed them in.
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    if (!selected[i]) continue;
    extra_names_.emplace_back(kSignals[i].name);
    extra_ids_.push_back(i);
  }
  extra_.resize(extra_ids_.size());
}

void TraceRecorder::reserve(std::size_t rows) {
  for (const ShiftTraceColumn& c : kShiftTraceColumns) (trace_.*c.member).reserve(rows);
  for (std::vector<double>& c : extra_) c.reserve(rows);
}

void TraceRecorder::clear() {
  trace_ = ShiftTrace{};
  for (std::vector<double>& c : extra_) c.clear();
}

void TraceRecorder::record(const SilSample& s) {
  const plant::PlantOutputs& o = *s.truth;
  trace_.time_s.push_back(s.time_s);
  trace_.gear_position_mm.push_back(o.gear_position_mm);
  trace_.sync_speed_difference_rad_s.push_back(o.sync_speed_difference_rad_s);
  trace_.seat_accel_m_s2.push_back(o.seat_accel_m_s2);
  trace_.gear_position_ref_mm.push_back(static_cast<double>(s.actuator->position_target_mm));
  trace_.sync_friction_torque_Nm.push_back(o.sync_friction_torque_Nm);
  trace_.engine_speed_rpm.push_back(o.engine_speed_rpm);
  trace_.input_shaft_speed_rpm.push_back(o.input_shaft_speed_rpm);
  trace_.sync_request.push_back(s.sync_request ? 1.0 : 0.0);
  trace_.output_shaft_speed_rpm.push_back(o.output_shaft_speed_rpm);
  for (std::size_t k = 0; k < extra_ids_.size(); ++k) extra_[k].push_back(kSignals[extra_ids_[k]].get(s));
}

std::vector<ExtraColumn> TraceRecorder::extra_columns() const {
  std::vector<ExtraColumn> extra;
  for (std::size_t k = 0; k < extra_.size(); ++k) {
    extra.push_back(ExtraColumn{extra_names_[k], &extra_[k], kSignals[extra_ids_[k]].unit});
  }
  return extra;
}

std::string TraceRecorder::csv(const EvaluationSettings& settings) const {
  return format_trace_csv(trace_, settings, extra_columns());
}

std::string TraceRecorder::mdf4(const EvaluationSettings& settings) const {
  return format_trace_mdf4(trace_, settings, extra_columns());
}

}  // namespace amtcal::calib
