#include "amtcal/calib/sil/scenario.hpp"

#include <stdexcept>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"
#include "amtcal/calib/sil/setting_ranges.hpp"

namespace amtcal::calib {
namespace {

constexpr Range kDuration_ms{kMinTrajectoryDuration_ms, kMaxTrajectoryDuration_ms};

Scenario read(ConfigFile& file) {
  ConfigTable& root = file.root();
  Scenario s;
  ConfigTable head = root.table("scenario");
  s.name = head.string("name");
  s.description = head.string_or("description", "");
  s.expected = head.string_or("expected", "");
  const std::string kind = head.string("kind", {"synchronizer-shift", "vehicle-shift"});
  head.finish();
  if (kind == "vehicle-shift") s.vehicle = read_vehicle_scenario(root);

  if (s.vehicle) {
    // The synchronizer-bench tables do not apply to a vehicle run (finish() names them).
  } else if (auto bench = root.optional_table("bench")) {
    SyncBenchSetup& b = s.bench;
    b.from_gear = static_cast<int>(bench->integer_or("from_gear", b.from_gear, 1, 5));
    b.to_gear = static_cast<int>(bench->integer_or("to_gear", b.to_gear, 1, 5));
    if (b.from_gear == b.to_gear) bench->fail("to_gear", "must differ from from_gear");
    b.input_shaft_speed_rpm =
        bench->number_or("input_shaft_speed_rpm", b.input_shaft_speed_rpm, kInputShaftSpeedRange_rpm);
    b.output_speed_held = bench->boolean_or("output_speed_held", b.output_speed_held);
    b.accumulator_pressure_bar =
        bench->number_or("accumulator_pressure_bar", b.accumulator_pressure_bar, kAccumulatorPressureRange_bar);
    b.battery_voltage_V = bench->number_or("battery_voltage_V", b.battery_voltage_V, kBatteryVoltageRange_V);
    b.settle_ms =
        static_cast<int>(bench->integer_or("settle_ms", b.settle_ms, kSettleRange_ms.min, kSettleRange_ms.max));
    bench->finish();
  }
  if (s.vehicle) {
  } else if (auto shift = root.optional_table("shift")) {
    SyncShiftRun& r = s.run;
    r.t1_ms = shift->number_or("t1_ms", r.t1_ms, kDuration_ms);
    r.t2_ms = shift->number_or("t2_ms", r.t2_ms, kDuration_ms);
    r.t3_ms = shift->number_or("t3_ms", r.t3_ms, kDuration_ms);
    r.controller = *controller_from_name(
        shift->string_or("controller", controller_name(r.controller), {"asmc", "asmc-nofuzzy", "asmc-nosmpc", "pi"}));
    r.tail_ms = static_cast<int>(shift->integer_or("tail_ms", r.tail_ms, kTailRange_ms.min, kTailRange_ms.max));
    shift->finish();
  }
  if (s.vehicle) {
  } else if (auto sensors = root.optional_table("sensors")) {
    s.run.noise = sensors->boolean_or("noise", s.run.noise);
    s.run.seed =
        static_cast<std::uint64_t>(sensors->integer_or("seed", 1, 0, static_cast<std::int64_t>(kMaxNoiseSeed)));
    sensors->finish();
  }
  if (auto trace = root.optional_table("trace")) {
    s.signals = TraceRecorder::parse_signal_list(trace->string_or("signals", ""));
    try {
      TraceRecorder check(s.signals);
    } catch (const std::invalid_argument& e) {
      trace->fail("signals", e.what());
    }
    trace->finish();
  }
  if (s.vehicle) {
  } else if (auto sweep = root.optional_table("sweep")) {
    Sweep w;
    w.parameter = sweep->string("parameter", {"t1_ms", "t2_ms", "t3_ms"});
    w.values_ms = sweep->numbers("values_ms", kDuration_ms, 1, 1000);
    sweep->finish();
    s.sweep = w;
  }
  root.finish();
  return s;
}

}  // namespace

std::vector<SyncShiftRun> Scenario::runs() const {
  if (!sweep) return {run};
  std::vector<SyncShiftRun> out;
  for (double v : sweep->values_ms) {
    SyncShiftRun r = run;
    if (sweep->parameter == "t1_ms") r.t1_ms = v;
    if (sweep->parameter == "t2_ms") r.t2_ms = v;
    if (sweep->parameter == "t3_ms") r.t3_ms = v;
    out.push_back(r);
  }
  return out;
}

Scenario default_scenario() {
  Scenario s;
  s.name = "default-1-2-synchronizer-shift";
  s.description = "1->2 synchronizer shift at 1660 1/min, thesis middle pick (92, 182, 84) ms";
  s.expected = "2nd engaged, five synchronizer stages in order";
  return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
  ConfigFile f = ConfigFile::load(path);
  return read(f);
}

Scenario parse_scenario(std::string_view text, const std::string& name) {
  ConfigFile f = ConfigFile::parse(text, name);
  return read(f);
}

}  // namespace amtcal::calib
