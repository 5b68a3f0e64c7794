// amtcal-sil: one SiL run of the real TCU actuator control against the plant (docs/SCENARIOS.md).
//   amtcal-sil [--scenario FILE] [--t1 MS --t2 MS --t3 MS] [--controller asmc|asmc-nofuzzy|asmc-nosmpc|pi]
//              [--noise] [--seed N] [--signals LIST] [--json] [--lcm-url URL] [--acceleration seat|output-speed]
//              --out TRACE.csv|TRACE.mf4
//   amtcal-sil --compare [--scenario FILE] [--noise] [--seed N]
//   --calibration FILE: the actuator calibration file (docs/TUNING.md) instead of the compiled-in
//   default; --controller / --compare then switch only its controller flags.
// Exit code 0 = every shift completed, 1 = a shift failed (the reason is printed),
// 2 = bad input (file:line:column: field: reason, or the option); calib/cli/command_line.hpp.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "amtcal/bus/can_log.hpp"
#include "amtcal/bus/node_telemetry.hpp"
#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/trace_mdf4.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"
#include "amtcal/calib/quality/criteria_report.hpp"
#include "amtcal/calib/sil/scenario.hpp"
#include "amtcal/calib/sil/tracking_comparison.hpp"
#include "amtcal/plant/plant_params.hpp"

namespace {

using namespace amtcal::calib;

struct Options {
  std::string scenario_path, out_path, controller, signals, lcm_url, calibration_path, can_log_path;
  std::string acceleration = "seat";  ///< a(t) of the criteria: seat or output-speed
  std::optional<double> t1, t2, t3;
  std::optional<std::uint64_t> seed;
  bool noise = false, json = false, compare = false;
};

/// OUT with "_<parameter><value>" before the extension, for the points of a sweep.
std::filesystem::path sweep_path(const std::filesystem::path& out, const std::string& parameter, double value) {
  std::filesystem::path p = out;
  p.replace_filename(out.stem().string() + fmt::format("_{}{:g}", parameter, value) + out.extension().string());
  return p;
}

Scenario scenario_with_overrides(const Options& o) {
  Scenario s = o.scenario_path.empty() ? default_scenario() : load_scenario(o.scenario_path);
  if (o.t1) s.run.t1_ms = *o.t1;
  if (o.t2) s.run.t2_ms = *o.t2;
  if (o.t3) s.run.t3_ms = *o.t3;
  if (!o.controller.empty()) s.run.controller = *controller_from_name(o.controller);
  if (o.noise) s.run.noise = true;
  if (o.seed) s.run.seed = *o.seed;
  if (!o.signals.empty()) s.signals = TraceRecorder::parse_signal_list(o.signals);
  return s;
}

AccelerationSource acceleration_source(const Options& o) { return *acceleration_source_from_name(o.acceleration); }

/// The calibration of --calibration FILE, if given.
std::optional<amtcal::tcu::ActuatorCalibration> file_calibration(const Options& o) {
  if (o.calibration_path.empty()) return std::nullopt;
  return read_actuator_calibration_csv(o.calibration_path).calibration;
}

/// The run with --calibration's file (if given) as its calibration, --controller's variant of it.
SyncShiftRun with_file_calibration(const Options& o, const std::optional<amtcal::tcu::ActuatorCalibration>& cal,
                                   SyncShiftRun run) {
  if (cal) run.calibration = o.controller.empty() ? *cal : actuator_calibration_for(run.controller, *cal);
  return run;
}

int run_compare(const Options& o) {
  const Scenario s = scenario_with_overrides(o);
  SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), s.bench);
  std::vector<TrackingCase> cases{{"default", s.run}};
  for (const TrackingCase& c : adaptability_sweeps(s.run)) cases.push_back(c);
  const auto cal = file_calibration(o);
  const std::vector<TrackingRow> rows = compare_controllers(bench, cases, all_controllers(), cal ? &*cal : nullptr);
  fmt::print("Position tracking (eq. 3.20), {} -> {}{}:\n{}", s.bench.from_gear, s.bench.to_gear,
             s.run.noise ? ", with sensor noise" : "", tracking_table(rows));
  bool all_ok = true;
  for (const TrackingRow& r : rows) all_ok = all_ok && r.completed;
  return all_ok ? 0 : 1;
}

/// The trace file's content: MDF4 for a .mf4 path, else CSV (docs/TRACE_FORMAT.md).
std::string trace_bytes(const TraceRecorder& recorder, const std::filesystem::path& out,
                        const EvaluationSettings& settings) {
  return is_mdf4_path(out) ? recorder.mdf4(settings) : recorder.csv(settings);
}

/// kind = "vehicle-shift": the complete TCU against the vehicle, one trace per listed shift
/// (OUT_<from>-<to>.csv when there are several); exit 1 when a run misses its [expect].
int run_vehicle(const Options& o, const Scenario& s) {
  // The complete TCU's calibration with the actuator part a bench run of these options would use.
  amtcal::tcu::TcuCalibration tcu_calibration = amtcal::tcu::default_calibration();
  tcu_calibration.actuator = run_calibration(with_file_calibration(o, file_calibration(o), s.run));
  bool all_ok = true;
  for (std::size_t i = 0; i < s.vehicle->runs.size(); ++i) {
    VehicleShiftSetup setup = s.vehicle->runs[i];
    if (o.noise) setup.noise = true;
    if (o.seed) setup.seed = *o.seed;
    setup.acceleration_source = acceleration_source(o);
    const amtcal::plant::PlantParams params = amtcal::plant::lupo_amt_parameters();
    TraceRecorder recorder(s.signals);
    // The run's bus in candump's log format, stamped with the simulated time, from the TCU's side.
    std::string can_log;
    const CanFrameObserver log_frame = [&can_log](double t_s, const amtcal::tcu::CanFrame& f, bool sent) {
      can_log += amtcal::bus::candump_log_line(
          amtcal::bus::from_tcu(f), std::llround(t_s * 1e6), "sil",
          sent ? amtcal::bus::CanLogDirection::Sent : amtcal::bus::CanLogDirection::Received);
    };
    const VehicleShiftResult r = run_vehicle_shift(params, setup, tcu_calibration, &recorder,
                                                   o.can_log_path.empty() ? CanFrameObserver{} : log_frame);
    std::filesystem::path out = o.out_path;
    std::filesystem::path log_out = o.can_log_path;
    const std::string& shift = s.vehicle->shift_names[i];
    if (s.vehicle->runs.size() > 1) {
      out.replace_filename(out.stem().string() + "_" + shift + out.extension().string());
      log_out.replace_filename(log_out.stem().string() + "_" + shift + log_out.extension().string());
    }
    if (!o.can_log_path.empty()) {
      try {
        write_file_atomically(log_out, can_log);
      } catch (const std::exception& e) {
        throw std::runtime_error(std::string("--can-log ") + e.what());
      }
    }
    // The header carries what the criteria were evaluated with, so `amtcal-calib evaluate` on the
    // file gives the same criteria; a run without a trigger keeps the defaults and the factor.
    EvaluationSettings trace_settings;
    trace_settings.output_speed_to_road_m_rad = amtcal::plant::output_speed_to_road_m_rad(params);
    if (r.evaluation_settings) trace_settings = *r.evaluation_settings;
    write_file_atomically(out, trace_bytes(recorder, out, trace_settings));
    if (o.json && r.criteria) {
      fmt::print("{}\n", criteria_to_json(*r.criteria));
    } else {
      fmt::print("{} {} -> {}\n  {}\n{}", s.name, shift, out.string(), vehicle_run_summary(r),
                 r.criteria ? criteria_to_text(*r.criteria) : std::string());
    }
    for (const std::string& why : check_vehicle_run(s.vehicle->expect, r)) {
      fmt::print(stderr, "amtcal-sil: {} {}: {}\n", s.name, shift, why);
      all_ok = false;
    }
  }
  return all_ok ? 0 : 1;
}

int run_shifts(const Options& o) {
  const Scenario s = scenario_with_overrides(o);
  if (s.vehicle) return run_vehicle(o, s);
  if (!o.can_log_path.empty()) {
    // The synchronizer bench drives the actuator control alone: no CAN frames exist.
    fmt::print(stderr, "amtcal-sil: --can-log: {} is not a vehicle-shift scenario, which has no CAN bus\n",
               o.scenario_path.empty() ? "the default scenario" : o.scenario_path);
    return 2;
  }
  SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), s.bench);
  std::unique_ptr<amtcal::bus::LcmPublisher> lcm;  // docs/BUSES.md: plant_state, tcu_state, shift_event, shift_quality
  if (!o.lcm_url.empty()) lcm = std::make_unique<amtcal::bus::LcmPublisher>(o.lcm_url);
  bool all_ok = true;
  const auto cal = file_calibration(o);
  for (const SyncShiftRun& scenario_run : s.runs()) {
    const SyncShiftRun run = with_file_calibration(o, cal, scenario_run);
    TraceRecorder recorder(s.signals);
    SyncShiftResult r = bench.run(run, recorder);
    if (!r.error && acceleration_source(o) != AccelerationSource::Seat) {
      // The bench scores with the seat; the same recorded trace scored with the chosen source.
      EvaluationSettings es = bench.evaluation_settings();
      es.acceleration_source = acceleration_source(o);
      r.criteria = evaluate_shift(recorder.shift_trace(), es);
    }
    std::filesystem::path out = o.out_path;
    if (s.sweep) {
      const double v =
          s.sweep->parameter == "t1_ms" ? run.t1_ms : (s.sweep->parameter == "t2_ms" ? run.t2_ms : run.t3_ms);
      out = sweep_path(out, s.sweep->parameter, v);
    }
    // The trace is written even for a failed shift: it is what explains the failure.
    write_file_atomically(out, trace_bytes(recorder, out, bench.evaluation_settings()));
    if (lcm) amtcal::bus::publish_sil_shift(*lcm, recorder, r.criteria, s.bench.from_gear, s.bench.to_gear);
    const std::string why = r.failure(s.bench.to_gear);
    if (o.json) {
      fmt::print("{}\n", criteria_to_json(r.criteria));
    } else {
      fmt::print("{} ({}, t = {:g}/{:g}/{:g} ms, {}) -> {}\n{}", s.name, controller_name(run.controller), run.t1_ms,
                 run.t2_ms, run.t3_ms, run.noise ? fmt::format("noise seed {}", run.seed) : "no noise", out.string(),
                 r.error ? std::string() : criteria_to_text(r.criteria));
    }
    if (!why.empty()) {
      fmt::print(stderr, "amtcal-sil: {}: {}\n", s.name, why);
      all_ok = false;
    }
  }
  return all_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"amtcal-sil: the TCU actuator control against the plant, one synchronizer shift (docs/SCENARIOS.md)"};
  Options o;
  app.add_option("--scenario", o.scenario_path,
                 "scenario file (TOML, docs/SCENARIOS.md); default: thesis 1->2, (92, 182, 84) ms")
      ->check(cli::input_file());
  app.add_option("--t1", o.t1, "pre-synchronization duration t1, ms")
      ->check(cli::finite_range(kMinTrajectoryDuration_ms, kMaxTrajectoryDuration_ms));
  app.add_option("--t2", o.t2, "synchronization duration t2, ms")
      ->check(cli::finite_range(kMinTrajectoryDuration_ms, kMaxTrajectoryDuration_ms));
  app.add_option("--t3", o.t3, "post-synchronization duration t3, ms")
      ->check(cli::finite_range(kMinTrajectoryDuration_ms, kMaxTrajectoryDuration_ms));
  app.add_option("--controller", o.controller, "synchronizer position controller")
      ->check(CLI::IsMember({"asmc", "asmc-nofuzzy", "asmc-nosmpc", "pi"}));
  app.add_flag("--noise", o.noise, "sensor noise (Fig. 3.28 position noise and the other channels)");
  app.add_option("--seed", o.seed, "sensor-noise seed")->check(cli::non_negative_integer(kMaxNoiseSeed));
  app.add_option("--signals", o.signals, "extra trace signals, comma separated, or 'all'");
  app.add_flag("--json", o.json, "print the criteria as one JSON object per shift (units in the keys)");
  app.add_option("--out", o.out_path, "trace to write: CSV, or MDF4 for a .mf4 name (docs/TRACE_FORMAT.md)")
      ->check(cli::output_file());
  app.add_option("--can-log", o.can_log_path,
                 "vehicle-shift scenarios: the TCU's CAN frames, candump log format, simulated time (docs/BUSES.md)")
      ->check(cli::output_file());
  app.add_option("--lcm-url", o.lcm_url, "also publish each shift on this LCM URL (memq://, file://; docs/BUSES.md)");
  app.add_option("--calibration", o.calibration_path,
                 "actuator calibration file (CSV, docs/TUNING.md); default: the one compiled into the TCU")
      ->check(cli::input_file());
  app.add_option("--acceleration", o.acceleration,
                 "a(t) of D, apos, jpos, jneg: seat (default) or output-speed (derived from the output shaft speed "
                 "as on the thesis's bench, Table 6.3)")
      ->check(CLI::IsMember({"seat", "output-speed"}));
  app.add_flag("--compare", o.compare, "controller comparison (Tables 3.6/3.7, Fig. 3.26/3.27) instead of one shift");
  app.callback([&o] {
    if (!o.compare && o.out_path.empty()) throw CLI::RequiredError("--out TRACE.csv (unless --compare)");
  });
  return cli::run_main(app, argc, argv, [&] { return o.compare ? run_compare(o) : run_shifts(o); });
}
