#include "amtcal/calib/jobs/tune_job.hpp"

#include <fmt/core.h>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <optional>
#include <set>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/csv_text.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"
#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/sil/setting_ranges.hpp"
#include "amtcal/plant/plant_params.hpp"

namespace amtcal::calib::jobs {
namespace {

std::vector<std::string> table_parameter_names() {
  std::vector<std::string> v;
  for (const tcu::ActuatorParamRange& r : tcu::kActuatorParamRanges) v.emplace_back(r.name);
  return v;
}

opt::GaSettings read_ga(ConfigTable& t, const opt::GaSettings& defaults) {
  opt::GaSettings g = defaults;
  g.population_size = static_cast<std::size_t>(t.integer_or("population", static_cast<std::int64_t>(g.population_size),
                                                            opt::kGaMinPopulation, opt::kGaMaxPopulation));
  g.max_generations = static_cast<std::size_t>(t.integer_or("generations", static_cast<std::int64_t>(g.max_generations),
                                                            opt::kGaMinGenerations, opt::kGaMaxGenerations));
  g.crossover_probability = t.number_or("crossover_probability", g.crossover_probability, {0.0, 1.0});
  g.mutation_probability = t.number_or("mutation_probability", g.mutation_probability, {0.0, 1.0});
  g.bits_per_mutation = static_cast<std::size_t>(
      t.integer_or("bits_per_mutation", static_cast<std::int64_t>(g.bits_per_mutation), 1, 4096));
  g.offspring_fraction = t.number_or("offspring_fraction", g.offspring_fraction, {1e-9, 1.0});
  g.selective_pressure = t.number_or("selective_pressure", g.selective_pressure, {1.0, 2.0});
  g.distinct_survivors = t.boolean_or("distinct_survivors", g.distinct_survivors);
  g.reuse_evaluations = t.boolean_or("reuse_evaluations", g.reuse_evaluations);
  g.seed = static_cast<std::uint64_t>(t.integer_or("seed", static_cast<std::int64_t>(g.seed), 0, INT64_MAX));
  return g;
}

TuneStageSettings read_stage(ConfigTable& t, std::size_t index, std::uint64_t job_seed) {
  TuneStageSettings s;
  s.name = t.string("name");
  const std::string kind = t.string("kind", {"parameters", "fuzzy-rules"});
  s.fuzzy_rules = kind == "fuzzy-rules";
  // The PI baseline is tuned like the ASMC, on its own genes (the comparison's baseline is then
  // as well tuned as the controller it is compared with); it has no SMPC or fuzzy tuner.
  s.pi = t.string_or("controller", "asmc", {"asmc", "pi"}) == "pi";
  s.smpc = s.pi ? false : t.boolean("smpc");
  s.fuzzy = s.pi ? false : t.boolean("fuzzy");
  if (s.pi && s.fuzzy_rules) t.fail("kind", "the PI baseline has no rule base (kind = \"parameters\")");
  if (s.fuzzy_rules) {
    if (t.has("parameters")) t.fail("parameters", "a fuzzy-rules stage tunes the rule base only (remove parameters)");
    if (!s.fuzzy) t.fail("fuzzy", "a fuzzy-rules stage needs the fuzzy tuner on (fuzzy = true)");
  } else {
    std::set<std::string> seen;
    for (const std::string& name : t.strings("parameters", table_parameter_names(), 1, 86)) {
      if (!seen.insert(name).second) t.fail("parameters", "'" + name + "' is listed twice");
      if ((name.rfind("sync_pi.", 0) == 0) != s.pi) {
        t.fail("parameters", "'" + name + "' is not a parameter of the " + (s.pi ? "PI baseline" : "ASMC") +
                                 " this stage tunes (controller = \"" + (s.pi ? "pi" : "asmc") + "\")");
      }
      s.parameters.push_back(opt::TunedParameter::from_table(name));
    }
    if (auto ranges = t.has("range") ? std::optional<std::vector<ConfigTable>>(t.tables("range")) : std::nullopt) {
      for (ConfigTable& r : *ranges) {
        const std::string name = r.string("parameter", table_parameter_names());
        opt::TunedParameter* p = nullptr;
        for (opt::TunedParameter& q : s.parameters) {
          if (q.name() == name) p = &q;
        }
        if (p == nullptr) r.fail("parameter", "'" + name + "' is not in this stage's parameters");
        const opt::TunedParameter table = opt::TunedParameter::from_table(name);
        const Range allowed{table.min, table.max};
        p->min = r.number_or("min", table.min, allowed);
        p->max = r.number_or("max", table.max, allowed);
        p->precision = r.number_or("precision", table.precision, {1e-9, table.max - table.min});
        if (!(p->min < p->max)) {
          r.fail("min", fmt::format("{} is not below max {} (inconsistent range)", format_double_exact(p->min),
                                    format_double_exact(p->max)));
        }
        r.finish();
      }
    }
  }
  const Range duration{kMinTrajectoryDuration_ms, kMaxTrajectoryDuration_ms};
  const std::vector<double> t1 = t.numbers("t1_ms", duration, 1, 64);
  const std::vector<double> t2 = t.numbers("t2_ms", duration, 1, 64);
  const std::vector<double> t3 = t.numbers("t3_ms", duration, 1, 64);
  if (t2.size() != t1.size())
    t.fail("t2_ms", fmt::format("has {} values, t1_ms has {} (one per case)", t2.size(), t1.size()));
  if (t3.size() != t1.size())
    t.fail("t3_ms", fmt::format("has {} values, t1_ms has {} (one per case)", t3.size(), t1.size()));
  for (std::size_t i = 0; i < t1.size(); ++i) s.cases.push_back({t1[i], t2[i], t3[i]});
  opt::GaSettings defaults;  // Table 3.2
  defaults.seed = job_seed + index;
  if (s.fuzzy_rules) defaults.population_size = 200;  // Table 3.2, fuzzy column
  if (auto ga = t.optional_table("ga")) {
    s.ga = read_ga(*ga, defaults);
    const std::size_t bits = s.fuzzy_rules ? tcu::kFuzzyRuleBits : [&] {
      std::size_t b = 0;
      for (const opt::TunedParameter& p : s.parameters) b += opt::bits_for_range(p.min, p.max, p.precision);
      return b;
    }();
    for (const opt::SettingError& e : opt::validate(s.ga, bits))
      ga->fail(e.field == "population_size" ? "population" : e.field, e.reason);
    ga->finish();
  } else {
    s.ga = defaults;
  }
  t.finish();
  return s;
}

std::string seconds_text(double s) {
  if (s < 120.0) return fmt::format("{:.0f} s", s);
  return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60.0), std::fmod(s, 60.0));
}

}  // namespace

const char* comparison_label(std::size_t row_kind) {
  switch (row_kind) {
    case 0:
      return "pi";
    case 1:
      return "asmc-hand-tuned";
    default:
      return "asmc-ga-tuned";
  }
}

TuneSettings read_tune_settings(ConfigFile& config) {
  ConfigTable& root = config.root();
  ConfigTable t = root.table("tune");
  TuneSettings s;
  s.seed = static_cast<std::uint64_t>(t.integer_or("seed", 1, 0, INT64_MAX));
  s.threads = static_cast<unsigned>(t.integer_or("threads", 0, 0, 256));
  s.noise = t.boolean_or("noise", false);
  s.noise_seed = static_cast<std::uint64_t>(t.integer_or("noise_seed", 1, 0, INT64_MAX));
  s.tail_ms = static_cast<int>(t.integer_or("tail_ms", 60, kTailRange_ms.min, kTailRange_ms.max));
  s.effort_weight_pct_per_A_s = t.number_or("effort_weight_pct_per_A_s", 0.0, {0.0, 1.0});
  s.compare = t.boolean_or("compare", true);
  s.start = t.string_or("start", "hand-tuned");
  if (s.start == "hand-tuned") {
    s.start_calibration = tcu::hand_tuned_actuator_calibration();
  } else if (s.start == "default") {
    s.start_calibration = tcu::default_actuator_calibration();
  } else {
    // A path relative to the config file's directory.
    std::filesystem::path p(s.start);
    if (p.is_relative()) p = std::filesystem::path(config.name()).parent_path() / p;
    s.start_calibration = read_actuator_calibration_csv(p).calibration;
  }
  if (auto b = t.optional_table("bench")) {
    s.bench.from_gear = static_cast<int>(b->integer_or("from_gear", s.bench.from_gear, 1, 5));
    s.bench.to_gear = static_cast<int>(b->integer_or("to_gear", s.bench.to_gear, 1, 5));
    if (s.bench.from_gear == s.bench.to_gear) b->fail("to_gear", "must differ from from_gear");
    s.bench.input_shaft_speed_rpm =
        b->number_or("input_shaft_speed_rpm", s.bench.input_shaft_speed_rpm, kInputShaftSpeedRange_rpm);
    s.bench.accumulator_pressure_bar =
        b->number_or("accumulator_pressure_bar", s.bench.accumulator_pressure_bar, kAccumulatorPressureRange_bar);
    b->finish();
  }
  if (t.has("check")) {
    for (ConfigTable& c : t.tables("check")) {
      SyncBenchSetup check = s.bench;
      check.from_gear = static_cast<int>(c.integer("from_gear", 1, 5));
      check.to_gear = static_cast<int>(c.integer("to_gear", 1, 5));
      if (check.from_gear == check.to_gear) c.fail("to_gear", "must differ from from_gear");
      check.input_shaft_speed_rpm =
          c.number_or("input_shaft_speed_rpm", s.bench.input_shaft_speed_rpm, kInputShaftSpeedRange_rpm);
      c.finish();
      s.engagement_checks.push_back(check);
    }
    if (s.engagement_checks.size() > 16) t.fail("check", "at most 16 [[tune.check]] tables");
  }
  std::vector<ConfigTable> stages = t.tables("stage");
  if (stages.empty() || stages.size() > 16) t.fail("stage", "needs 1 to 16 [[tune.stage]] tables");
  std::set<std::string> names;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    s.stages.push_back(read_stage(stages[i], i, s.seed));
    if (!names.insert(s.stages.back().name).second)
      stages[i].fail("name", "'" + s.stages.back().name + "' is used twice");
  }
  t.finish();
  root.finish();
  return s;
}

TuneOutcome run_tune(const TuneSettings& s, const std::function<void(const TuneProgress&)>& progress,
                     const StopPoll& stop) {
  using Clock = std::chrono::steady_clock;
  const plant::PlantParams params = plant::lupo_amt_parameters();
  TuneOutcome out;
  tcu::ActuatorCalibration carried = s.start_calibration;
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const TuneStageSettings& st = s.stages[k];
    opt::ControllerTuningSpec spec;
    spec.parameters = st.parameters;
    spec.fuzzy_rules = st.fuzzy_rules;
    spec.base = carried;
    spec.base.asmc.smpc_enabled = st.smpc;
    spec.base.asmc.fuzzy_enabled = st.fuzzy;
    spec.base.use_pi_baseline = st.pi;
    spec.cases = st.cases;
    spec.noise = s.noise;
    spec.noise_seed = s.noise_seed;
    spec.tail_ms = s.tail_ms;
    spec.effort_weight_pct_per_A_s = s.effort_weight_pct_per_A_s;
    spec.engagement_checks = s.engagement_checks;
    const opt::ControllerTuningProblem problem(params, s.bench, spec);
    opt::BatchEvaluator evaluator(problem, s.threads);
    const opt::Vector start_x = problem.decision_of(spec.base);
    TuneStageResult r;
    r.name = st.name;
    r.chromosome_bits = problem.layout().chromosome_bits();
    {
      opt::TuningBenches benches = problem.make_benches();
      r.start_score = opt::score_tracking(benches, spec.base, spec);
    }
    const std::uint64_t offspring =
        static_cast<std::uint64_t>(std::llround(st.ga.offspring_fraction * static_cast<double>(st.ga.population_size)));
    const auto t0 = Clock::now();
    const opt::GaResult ga = opt::run_ga(
        evaluator, problem.layout(), st.ga,
        [&](const opt::GaProgress& p) {
          if (progress)
            progress(TuneProgress{k + 1, s.stages.size(), st.name, p, std::max<std::uint64_t>(offspring, 1)});
          // Safe point: between generations, nothing written yet.
          if (const int sig = stop_requested(stop)) {
            throw Interrupted(sig,
                              fmt::format("tune stopped after generation {}/{} of stage {}/{} ({}); nothing written",
                                          p.generation, p.max_generations, k + 1, s.stages.size(), st.name));
          }
        },
        {start_x});
    r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    r.history = ga.history;
    r.best_objective = ga.best.objective;
    r.evaluations = ga.evaluations;
    r.reused_evaluations = ga.reused_evaluations;
    r.failed_evaluations = ga.failed_evaluations;
    for (const opt::FailureRecord& f : evaluator.failures()) {
      if (r.failure_samples.size() < 5) r.failure_samples.push_back(f.cause);
      if (r.failures.size() < kMaxSavedFailures) {
        r.failures.push_back(TuneFailure{f.evaluation_index, f.cause, problem.calibration_for(f.x)});
      }
    }
    // Carry the tuned values, keep the carried flags (the stage's switches were for scoring only).
    tcu::ActuatorCalibration next = problem.calibration_for(ga.best.x);
    {
      opt::TuningBenches benches = problem.make_benches();
      r.best_score = opt::score_tracking(benches, next, spec);
    }
    next.asmc.smpc_enabled = carried.asmc.smpc_enabled;
    next.asmc.fuzzy_enabled = carried.asmc.fuzzy_enabled;
    next.use_pi_baseline = carried.use_pi_baseline;
    carried = next;
    out.stages.push_back(r);
  }
  out.tuned = carried;

  std::string& sum = out.summary;
  sum += "amtcal-calib tune: GA controller tuning (thesis §3.3.2), objective e_NRMS (eq. 3.20) as a fraction\n";
  if (s.effort_weight_pct_per_A_s > 0.0) {
    sum += fmt::format("  + valve effort: {:g} % per A/s of PCV current-target variation (docs/TUNING.md)\n",
                       s.effort_weight_pct_per_A_s);
  }
  sum += fmt::format("bench: {} -> {}, n1 {:g} 1/min, {}; start calibration: {}; seed {}\n\n", s.bench.from_gear,
                     s.bench.to_gear, s.bench.input_shaft_speed_rpm, s.noise ? "sensor noise" : "no sensor noise",
                     s.start, s.seed);
  sum += fmt::format("{:<16} {:>5} {:>5} {:>4} {:>7} {:>7} {:>8} {:>10} {:>11} {:>13} {:>13} {:>13}\n", "stage", "bits",
                     "pop", "gen", "evals", "reused", "failed", "wall", "evals/s", "objective %", "e_NRMS %",
                     "effort A/s");
  for (std::size_t k = 0; k < out.stages.size(); ++k) {
    const TuneStageResult& r = out.stages[k];
    sum += fmt::format(
        "{:<16} {:>5} {:>5} {:>4} {:>7} {:>7} {:>8} {:>10} {:>11.1f} {:>6.2f}->{:<6.2f} {:>6.2f}->{:<6.2f} "
        "{:>6.1f}->{:<6.1f}\n",
        r.name, r.chromosome_bits, s.stages[k].ga.population_size, s.stages[k].ga.max_generations, r.evaluations,
        r.reused_evaluations, r.failed_evaluations, seconds_text(r.wall_s),
        r.wall_s > 0.0 ? static_cast<double>(r.evaluations) / r.wall_s : 0.0, 100.0 * r.start_score.objective,
        100.0 * r.best_objective, 100.0 * r.start_score.e_nrms, 100.0 * r.best_score.e_nrms, r.start_score.effort_A_s,
        r.best_score.effort_A_s);
    for (const std::string& f : r.failure_samples) sum += "    failure: " + f + "\n";
    if (!r.failures.empty()) {
      sum += fmt::format("    ({} failed calibration(s) saved: failures.csv, failures/)\n", r.failures.size());
    }
  }
  sum +=
      "(per stage: means over the stage's own cases, with the stage's controller parts; an incomplete shift\n"
      " adds 100 % to the objective — see docs/TUNING.md)\n";

  if (s.compare) {
    SyncShiftBench bench(params, s.bench);
    SyncShiftRun base;
    base.noise = s.noise;
    base.seed = s.noise_seed;
    base.tail_ms = s.tail_ms;
    std::vector<TrackingCase> cases{{"default", base}};
    for (const TrackingCase& c : adaptability_sweeps(base)) cases.push_back(c);
    // The PI baseline of the tuned file: GA-tuned when the config has a PI stage, else the start's.
    const tcu::ActuatorCalibration pi = [&] {
      tcu::ActuatorCalibration c = out.tuned;
      c.use_pi_baseline = true;
      return c;
    }();
    const std::vector<tcu::ActuatorCalibration> cals{pi, s.start_calibration, out.tuned};
    TraceRecorder recorder;
    for (std::size_t kind = 0; kind < cals.size(); ++kind) {
      for (const TrackingCase& c : cases) {
        SyncShiftRun run = c.run;
        run.calibration = cals[kind];
        run.stop_once_evaluated = false;  // the fixed window is the whole trajectory and tail
        const SyncShiftResult res = bench.run(run, recorder);
        TrackingRow row;
        row.controller = kind == 0 ? SyncController::Pi : SyncController::Asmc;
        row.case_name = std::string(comparison_label(kind)) + "|" + c.name;
        row.t1_ms = run.t1_ms;
        row.t2_ms = run.t2_ms;
        row.t3_ms = run.t3_ms;
        row.failure = res.failure(s.bench.to_gear);
        row.completed = row.failure.empty();
        row.effort_A_s = res.current_target_variation_A_s();
        if (!res.error) fixed_window_tracking(recorder.shift_trace(), row);
        out.comparison.push_back(row);
      }
    }
    sum +=
        "\nPosition tracking (eq. 3.20, fixed window), Table 3.7 (thesis: PI 2.2/0.7/1.7, hand-tuned 0.9/0.3/0.8,\n"
        "GA 0.7/0.2/0.6 for e_max mm / e_RMS mm / e_NRMS %):\n";
    sum += fmt::format("{:<16} {:<16} {:>12} {:>9} {:>9} {:>9} {:>10}  {}\n", "controller", "case", "t1/t2/t3 ms",
                       "e_max mm", "e_RMS mm", "e_NRMS %", "effort A/s", "shift");
    for (std::size_t kind = 0; kind < cals.size(); ++kind) {
      double mean = 0.0;
      int n = 0, done = 0;
      for (const TrackingRow& r : out.comparison) {
        const std::string label = r.case_name.substr(0, r.case_name.find('|'));
        if (label != comparison_label(kind)) continue;
        sum += fmt::format("{:<16} {:<16} {:>12} {:>9.3f} {:>9.3f} {:>9.2f} {:>10.1f}  {}\n", label,
                           r.case_name.substr(r.case_name.find('|') + 1),
                           fmt::format("{:g}/{:g}/{:g}", r.t1_ms, r.t2_ms, r.t3_ms), r.e_max_mm, r.e_rms_mm,
                           r.e_nrms_pct, r.effort_A_s, r.completed ? "completed" : r.failure);
        mean += r.e_nrms_pct;
        ++n;
        done += r.completed ? 1 : 0;
      }
      sum += fmt::format("{:<16} mean e_NRMS {:.2f} %, {} of {} shifts completed\n", comparison_label(kind),
                         n > 0 ? mean / n : 0.0, done, n);
    }
  }
  return out;
}

std::string format_tune_history_csv(const std::vector<TuneStageResult>& stages) {
  std::string s = "stage,generation,max_fitness,mean_fitness,best_e_nrms,evaluations\n";
  for (const TuneStageResult& r : stages) {
    for (const opt::GenerationStats& g : r.history) {
      s += fmt::format("{},{},{},{},{},{}\n", r.name, g.generation, format_double_exact(g.max_fitness),
                       format_double_exact(g.mean_fitness), format_double_exact(g.best_objective), g.evaluations);
    }
  }
  return s;
}

std::string format_tracking_csv(const std::vector<TrackingRow>& rows) {
  std::string s = "controller,case,t1_ms,t2_ms,t3_ms,e_max_mm,e_rms_mm,e_nrms_pct,effort_A_s,completed\n";
  for (const TrackingRow& r : rows) {
    const std::size_t bar = r.case_name.find('|');
    s += fmt::format("{},{},{:g},{:g},{:g},{},{},{},{},{}\n", r.case_name.substr(0, bar), r.case_name.substr(bar + 1),
                     r.t1_ms, r.t2_ms, r.t3_ms, format_double_exact(r.e_max_mm), format_double_exact(r.e_rms_mm),
                     format_double_exact(r.e_nrms_pct), format_double_exact(r.effort_A_s), r.completed ? 1 : 0);
  }
  return s;
}

namespace {

// failures.csv (stage, evaluation, calibration file, cause) and failures/<stage>_<evaluation>.csv,
// the calibration each failed evaluation ran with; nothing when no evaluation failed.
void write_tune_failures(OutputSet& out, const std::vector<TuneStageResult>& stages,
                         const CalibrationMetadata& tuned_metadata) {
  std::string list = "stage,evaluation,calibration_file,cause\n";
  bool any = false;
  for (const TuneStageResult& st : stages) {
    for (const TuneFailure& f : st.failures) {
      any = true;
      const std::string file = fmt::format("failures/{}_{:06d}.csv", st.name, f.evaluation_index);
      ActuatorCalibrationFile c;
      c.metadata = tuned_metadata;
      c.metadata.name = fmt::format("failed_{}_{:06d}", st.name, f.evaluation_index);
      c.metadata.source += fmt::format(" (stage {}, evaluation {}, failed: {})", st.name, f.evaluation_index, f.cause);
      c.calibration = f.calibration;
      out.write(file, format_actuator_calibration_csv(c));
      list += fmt::format("{},{},{},{}\n", st.name, f.evaluation_index, file, csv_quoted_text(f.cause));
    }
  }
  if (any) out.write("failures.csv", list);
}

}  // namespace

void write_tune_outputs(const std::filesystem::path& out_dir, const TuneOutcome& outcome,
                        const std::string& config_text, const std::string& config_name, const StopPoll& stop) {
  OutputSet out(out_dir, {"calibration.csv", "history.csv", "tracking.csv", "summary.txt", "config.toml",
                          "failures.csv", "failures"});
  ActuatorCalibrationFile f;
  f.metadata.name = "actuator_tuned";
  f.metadata.source = "amtcal-calib tune --config " + config_name;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char iso[32];
  std::strftime(iso, sizeof iso, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  f.metadata.created = iso;
  f.metadata.tool_version = AMTCAL_CALIB_VERSION;
  f.calibration = outcome.tuned;
  out.write("calibration.csv", format_actuator_calibration_csv(f));
  out.write("history.csv", format_tune_history_csv(outcome.stages));
  out.write("tracking.csv", format_tracking_csv(outcome.comparison));
  out.write("summary.txt", outcome.summary);
  out.write("config.toml", config_text);
  write_tune_failures(out, outcome.stages, f.metadata);
  // Safe point: everything is staged, nothing swapped yet (the OutputSet removes the staging).
  if (const int sig = stop_requested(stop)) {
    throw Interrupted(sig, "tune stopped before replacing " + out.out_dir().string() + "; it is as it was");
  }
  out.commit();
}

}  // namespace amtcal::calib::jobs
