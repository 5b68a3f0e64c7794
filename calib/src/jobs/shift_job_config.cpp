#include "amtcal/calib/jobs/shift_job_config.hpp"

#include <filesystem>
#include <optional>
#include <vector>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/fnv1a.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/sil/setting_ranges.hpp"

namespace amtcal::calib::jobs {
namespace {

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (SyncController c : all_controllers()) names.emplace_back(controller_name(c));
  return names;
}

}  // namespace

ShiftJobConfig read_shift_job_config(ConfigFile& config) {
  ConfigTable& root = config.root();
  ShiftJobConfig c;
  if (std::optional<ConfigTable> t = root.optional_table("operating_point")) {
    SyncBenchSetup& s = c.setup;
    s.from_gear = static_cast<int>(t->integer_or("from_gear", s.from_gear, 1, 5));
    s.to_gear = static_cast<int>(t->integer_or("to_gear", s.to_gear, 1, 5));
    if (s.from_gear == s.to_gear) t->fail("to_gear", "must differ from from_gear");
    s.input_shaft_speed_rpm = t->number_or("input_shaft_speed_rpm", s.input_shaft_speed_rpm, kInputShaftSpeedRange_rpm);
    s.output_speed_held = t->boolean_or("output_speed_held", s.output_speed_held);
    s.accumulator_pressure_bar =
        t->number_or("accumulator_pressure_bar", s.accumulator_pressure_bar, kAccumulatorPressureRange_bar);
    s.battery_voltage_V = t->number_or("battery_voltage_V", s.battery_voltage_V, kBatteryVoltageRange_V);
    s.settle_ms = static_cast<int>(t->integer_or("settle_ms", s.settle_ms, kSettleRange_ms.min, kSettleRange_ms.max));
    t->finish();
  }
  if (std::optional<ConfigTable> t = root.optional_table("controller")) {
    SyncShiftRun& r = c.run;
    const std::string type = t->string_or("type", controller_name(r.controller), controller_names());
    r.controller = *controller_from_name(type);
    r.noise = t->boolean_or("noise", r.noise);
    r.seed = static_cast<std::uint64_t>(t->integer_or("noise_seed", static_cast<std::int64_t>(r.seed), 0, INT64_MAX));
    r.tail_ms = static_cast<int>(t->integer_or("tail_ms", r.tail_ms, kTailRange_ms.min, kTailRange_ms.max));
    if (t->has("calibration")) {
      std::filesystem::path p(t->string("calibration"));
      if (p.is_relative()) p = std::filesystem::path(config.name()).parent_path() / p;
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec)) t->fail("calibration", "cannot open '" + p.string() + "'");
      c.calibration_file = p.string();
      const tcu::ActuatorCalibration base = read_actuator_calibration_csv(p).calibration;
      r.calibration = t->has("type") ? actuator_calibration_for(r.controller, base) : base;
    }
    t->finish();
  }
  return c;
}

std::string describe(const ShiftJobConfig& c) {
  const SyncBenchSetup& s = c.setup;
  const SyncShiftRun& r = c.run;
  // The calibration the shifts really use (a changed compiled-in default changes it too).
  const tcu::ActuatorCalibration effective = run_calibration(r);
  return "from_gear=" + std::to_string(s.from_gear) + " to_gear=" + std::to_string(s.to_gear) +
         " input_shaft_speed_rpm=" + format_double_exact(s.input_shaft_speed_rpm) +
         " output_speed_held=" + (s.output_speed_held ? "true" : "false") +
         " accumulator_pressure_bar=" + format_double_exact(s.accumulator_pressure_bar) +
         " battery_voltage_V=" + format_double_exact(s.battery_voltage_V) +
         " settle_ms=" + std::to_string(s.settle_ms) + " controller=" + controller_name(r.controller) +
         " noise=" + (r.noise ? "true" : "false") + " noise_seed=" + std::to_string(r.seed) +
         " tail_ms=" + std::to_string(r.tail_ms) + " calibration=" + (r.calibration ? "file:" : "tcu-default:") +
         std::to_string(fnv1a(format_actuator_calibration_csv({CalibrationMetadata{}, effective})));
}

}  // namespace amtcal::calib::jobs
