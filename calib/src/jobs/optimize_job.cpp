#include "amtcal/calib/jobs/optimize_job.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/csv_text.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/opt/moo_evaluation_cache.hpp"
#include "amtcal/calib/problems/shift_problem.hpp"

namespace amtcal::calib::jobs {
namespace {

constexpr const char* kCheckpointFormat = "amtcal-optimize-checkpoint 1";
constexpr const char* kCheckpointFile = "checkpoint.json";

/// The final set re-simulated with every criterion: objectives (D, tsyn, jpos, apos, jneg, Wear).
class ShiftCriteriaProblem : public opt::Problem {
 public:
  ShiftCriteriaProblem(const plant::PlantParams& params, const ShiftJobConfig& c, const PreShiftState& pre)
      : params_(params), config_(c), pre_(pre) {}
  std::string name() const override { return "sil-shift-criteria"; }
  opt::Bounds bounds() const override { return opt::ShiftProblem::box(); }
  std::size_t objective_count() const override { return 6; }
  std::unique_ptr<opt::Evaluator> make_evaluator() const override;

 private:
  plant::PlantParams params_;
  ShiftJobConfig config_;
  PreShiftState pre_;
};

class ShiftCriteriaEvaluator : public opt::Evaluator {
 public:
  ShiftCriteriaEvaluator(const plant::PlantParams& params, const ShiftJobConfig& c, const PreShiftState& pre)
      : bench_(params, c.setup, pre), run_(c.run) {}
  opt::Evaluation evaluate(const opt::Vector& x) override {
    SyncShiftRun run = run_;
    run.t1_ms = x[0];
    run.t2_ms = x[1];
    run.t3_ms = x[2];
    run.stop_once_evaluated = true;  // only the criteria are needed
    const SyncShiftResult r = bench_.run(run);
    opt::Evaluation e;
    e.failure = r.failure(bench_.setup().to_gear);
    if (!e.failure.empty() || !r.criteria.wear_J) {
      e.ok = false;
      if (e.failure.empty()) e.failure = "no wear (the trace lacks the synchronizer friction torque)";
      return e;
    }
    const ShiftCriteria& k = r.criteria;
    e.objectives = {k.D_m_s3, k.tsyn_ms, k.jpos_m_s3, k.apos_m_s2, k.jneg_m_s3, *k.wear_J};
    return e;
  }

 private:
  SyncShiftBench bench_;
  SyncShiftRun run_;
};

std::unique_ptr<opt::Evaluator> ShiftCriteriaProblem::make_evaluator() const {
  return std::make_unique<ShiftCriteriaEvaluator>(params_, config_, pre_);
}

/// Thrown from the generation callback when hooks.keep_going says stop.
struct StopRequested {
  std::size_t generation;
};

nlohmann::json checkpoint_json(const OptimizeSettings& s, const opt::EvaluationCache& cache, std::size_t generation,
                               std::uint64_t evaluations, double wall_s) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& [x, e] : cache.entries()) {
    entries.push_back(nlohmann::json::array({x, e.ok, e.objectives, e.failure}));
  }
  nlohmann::json j;
  j["format"] = kCheckpointFormat;
  j["fingerprint"] = s.fingerprint();
  j["generation"] = generation;
  j["evaluations"] = evaluations;
  j["wall_s"] = wall_s;
  j["cache"] = std::move(entries);
  return j;
}

struct Checkpoint {
  std::size_t generation = 0;
  double wall_s = 0.0;
  std::vector<std::pair<opt::Vector, opt::Evaluation>> cache;
};

[[noreturn]] void checkpoint_error(const std::string& file, const std::string& key, const std::string& reason) {
  throw InputError(file, 0, 0, key, reason);
}

/// The one check of a checkpoint before it is resumed: format and fingerprint, a generation
/// 0 .. the configured limit, counts that are integers >= 0 with the distinct evaluations at
/// most the evaluations, a finite wall time, and every cache entry [x, ok, objectives, failure]
/// an x of the decision box on the decision grid (once), two finite objectives for a completed
/// shift or a cause for a failed one. InputError naming the file and the first wrong key.
Checkpoint read_checkpoint(const std::filesystem::path& path, const OptimizeSettings& s) {
  const std::string file = path.string();
  const std::string content = read_input_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(content);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, 0, "", std::string("not a checkpoint: ") + e.what());
  }
  const auto fail = [&file](const std::string& key, const std::string& reason) { checkpoint_error(file, key, reason); };
  // Every value read through `at`, so a type error names its key.
  const auto at = [&](const nlohmann::json& parent, const auto& key, const std::string& name) -> const nlohmann::json& {
    try {
      return parent.at(key);
    } catch (const nlohmann::json::exception& e) {
      checkpoint_error(file, name, e.what());
    }
  };
  const auto count = [&](const char* key) {
    const nlohmann::json& v = at(j, key, key);
    if (!v.is_number_unsigned()) fail(key, "must be an integer >= 0");
    return v.get<std::uint64_t>();
  };
  const auto text = [&](const char* key) {
    const nlohmann::json& v = at(j, key, key);
    if (!v.is_string()) fail(key, "must be a string");
    return v.get<std::string>();
  };
  if (!j.is_object()) fail("", "not a checkpoint (a JSON object expected)");
  if (text("format") != kCheckpointFormat) fail("format", "not '" + std::string(kCheckpointFormat) + "'");
  const std::string fingerprint = text("fingerprint");
  if (fingerprint != s.fingerprint()) {
    fail("fingerprint",
         "the checkpoint was written for another configuration (only threads may change on resume): checkpoint '" +
             fingerprint + "', config '" + s.fingerprint() + "'");
  }
  Checkpoint c;
  const std::uint64_t generation = count("generation");
  if (s.generations > 0 && generation > s.generations) {
    fail("generation",
         std::to_string(generation) + " exceeds the configured generations " + std::to_string(s.generations));
  }
  c.generation = static_cast<std::size_t>(generation);
  const std::uint64_t evaluations = count("evaluations");
  if (s.evaluations > 0 && evaluations > s.evaluations) {
    fail("evaluations",
         std::to_string(evaluations) + " exceeds the configured evaluations " + std::to_string(s.evaluations));
  }
  const nlohmann::json& wall = at(j, "wall_s", "wall_s");
  if (!wall.is_number() || !std::isfinite(wall.get<double>()) || wall.get<double>() < 0.0) {
    fail("wall_s", "must be a finite time >= 0");
  }
  c.wall_s = wall.get<double>();
  const nlohmann::json& cache = at(j, "cache", "cache");
  if (!cache.is_array()) fail("cache", "must be an array");
  if (cache.size() > evaluations) {
    fail("cache", std::to_string(cache.size()) +
                      " distinct evaluations, more than evaluations = " + std::to_string(evaluations));
  }
  std::set<opt::Vector> seen;
  for (std::size_t i = 0; i < cache.size(); ++i) {
    const std::string key = "cache[" + std::to_string(i) + "]";
    const nlohmann::json& e = cache[i];
    if (!e.is_array() || e.size() != 4) fail(key, "[x, ok, objectives, failure] expected");
    opt::Evaluation ev;
    opt::Vector x;
    try {
      x = e[0].get<opt::Vector>();
      ev.ok = e[1].get<bool>();
      ev.objectives = e[2].get<opt::Vector>();
      ev.failure = e[3].get<std::string>();
    } catch (const nlohmann::json::exception& ex) {
      fail(key, ex.what());
    }
    const std::string why = opt::ShiftProblem::decision_error(x, s.decision_step_ms);
    if (!why.empty()) fail(key + "[0]", why);
    if (!seen.insert(x).second) fail(key + "[0]", "the same x is recorded twice");
    if (ev.ok) {
      if (ev.objectives.size() != 2) fail(key + "[2]", "(D, tsyn) expected");
      for (double v : ev.objectives) {
        if (!std::isfinite(v)) fail(key + "[2]", "not finite");
      }
    } else if (ev.failure.empty()) {
      fail(key + "[3]", "a failed shift without a cause");
    }
    c.cache.emplace_back(std::move(x), std::move(ev));
  }
  return c;
}

std::string point_fields(const ShiftPoint& p) {
  return format_double_exact(p.t1_ms) + "," + format_double_exact(p.t2_ms) + "," + format_double_exact(p.t3_ms) + "," +
         format_double_exact(p.D_m_s3) + "," + format_double_exact(p.tsyn_ms) + "," + format_double_exact(p.jpos_m_s3) +
         "," + format_double_exact(p.apos_m_s2) + "," + format_double_exact(p.jneg_m_s3) + "," +
         format_double_exact(p.wear_J);
}

constexpr const char* kPointHeader = "t1_ms,t2_ms,t3_ms,D_m_s3,tsyn_ms,jpos_m_s3,apos_m_s2,jneg_m_s3,wear_J";

std::string pick_name(const opt::FrontPicks& p, std::size_t i) {
  std::string s;
  if (i == p.sport) s += "sport";
  if (i == p.middle) s += std::string(s.empty() ? "" : "+") + "middle";
  if (i == p.comfort) s += std::string(s.empty() ? "" : "+") + "comfort";
  return s;
}

nlohmann::json point_json(const ShiftPoint& p) {
  return {{"t1_ms", p.t1_ms},         {"t2_ms", p.t2_ms},         {"t3_ms", p.t3_ms},
          {"D_m_s3", p.D_m_s3},       {"tsyn_ms", p.tsyn_ms},     {"jpos_m_s3", p.jpos_m_s3},
          {"apos_m_s2", p.apos_m_s2}, {"jneg_m_s3", p.jneg_m_s3}, {"wear_J", p.wear_J}};
}

}  // namespace

std::string OptimizeSettings::fingerprint() const {
  return "algorithm=" + algorithm + " seed=" + std::to_string(seed) + " population=" + std::to_string(population) +
         " mutation=" + mutation + " generations=" + std::to_string(generations) +
         " evaluations=" + std::to_string(evaluations) + " coverage_successive=" + std::to_string(coverage_successive) +
         " coverage_threshold=" + format_double_exact(coverage_threshold) +
         " decision_step_ms=" + format_double_exact(decision_step_ms) + " " + describe(shift);
}

opt::RunControl OptimizeSettings::run_control() const {
  opt::RunControl rc;
  rc.seed = seed;
  rc.max_generations = generations;
  rc.max_evaluations = evaluations;
  rc.coverage_successive = coverage_successive;
  rc.coverage_threshold = coverage_threshold;
  if (decision_step_ms > 0.0) rc.decision_step = {decision_step_ms};
  return rc;
}

OptimizeSettings read_optimize_settings(ConfigFile& config) {
  ConfigTable& root = config.root();
  ConfigTable t = root.table("optimize");
  OptimizeSettings s;
  s.algorithm = t.string_or("algorithm", s.algorithm, opt::algorithm_keys());
  s.seed = static_cast<std::uint64_t>(t.integer("seed", 0, INT64_MAX));  // explicit: no default seed
  s.population = static_cast<std::size_t>(t.integer_or("population", static_cast<std::int64_t>(s.population),
                                                       opt::kMinMooPopulation, opt::kMaxMooPopulation));
  s.mutation = t.string_or("mutation", s.mutation, opt::mutation_preset_keys());
  const std::string why =
      opt::moo_settings_error(opt::parse_algorithm(s.algorithm), s.population, opt::parse_mutation_preset(s.mutation));
  if (!why.empty()) t.fail("population", why);
  s.generations = static_cast<std::size_t>(t.integer_or("generations", 22, 0, opt::kMaxMooGenerations));
  s.evaluations = static_cast<std::uint64_t>(t.integer_or("evaluations", 0, 0, opt::kMaxMooEvaluations));
  if (s.generations == 0 && s.evaluations == 0) {
    t.fail("generations", "set generations and/or evaluations (both 0 means the run never ends)");
  }
  s.coverage_successive =
      static_cast<std::size_t>(t.integer_or("coverage_successive", 0, 0, opt::kMaxCoverageSuccessive));
  s.coverage_threshold = t.number_or("coverage_threshold", s.coverage_threshold, {0.0, 1.0});
  s.decision_step_ms = t.number_or("decision_step_ms", s.decision_step_ms, {0.0, opt::kMaxDecisionStep_ms});
  s.threads = static_cast<unsigned>(t.integer_or("threads", 0, 0, 256));
  t.finish();
  s.shift = read_shift_job_config(config);
  root.finish();
  return s;
}

OptimizeOutcome run_optimize(const OptimizeSettings& s, const std::filesystem::path& out_dir, bool resume,
                             const OptimizeHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed_s = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto say = [&hooks](const std::string& line) {
    if (hooks.progress) hooks.progress(line);
  };
  const std::filesystem::path checkpoint_path = out_dir / kCheckpointFile;

  OptimizeOutcome out;
  OptimizeStats& st = out.stats;
  opt::EvaluationCache cache;
  if (resume) {
    const Checkpoint c = read_checkpoint(checkpoint_path, s);
    for (const auto& [x, e] : c.cache) cache.insert(x, e);
    st.resumed = true;
    st.resumed_after_generation = c.generation;
    st.wall_s_before_resume = c.wall_s;
    say(fmt::format("resuming after generation {} ({} recorded evaluations, {:.1f} s so far)", c.generation,
                    c.cache.size(), c.wall_s));
  }
  st.checkpoint_entries = cache.size();

  say("settling the pre-shift state");
  const plant::PlantParams params = plant::lupo_amt_parameters();
  const opt::ShiftProblem shift(params, s.shift.setup, s.shift.run);
  const opt::CachedProblem problem(shift, cache);
  opt::BatchEvaluator evaluator(problem, s.threads);
  st.threads = evaluator.thread_count();
  std::filesystem::create_directories(out_dir);

  opt::RunControl rc = s.run_control();
  rc.on_generation = [&](const opt::Progress& p) {
    const bool replayed = st.resumed && p.generation <= st.resumed_after_generation;
    if (!replayed) {
      const nlohmann::json j =
          checkpoint_json(s, cache, p.generation, p.evaluations, st.wall_s_before_resume + elapsed_s());
      write_file_atomically(checkpoint_path, j.dump());
    }
    std::string coverage = p.coverage >= 0.0 ? fmt::format(", coverage {:.3f}", p.coverage) : "";
    say(fmt::format("{} generation {}{}: {} evaluations, {} simulated, front {}{}, {:.1f} s{}", p.algorithm,
                    p.generation, s.generations > 0 ? "/" + std::to_string(s.generations) : "", p.evaluations,
                    cache.simulations(), p.front_size, coverage, elapsed_s(), replayed ? " (replayed)" : ""));
    if (!replayed && hooks.keep_going && !hooks.keep_going(p.generation)) throw StopRequested{p.generation};
  };

  try {
    out.result = opt::run_moo(opt::parse_algorithm(s.algorithm), evaluator, s.population,
                              opt::parse_mutation_preset(s.mutation), rc);
  } catch (const StopRequested& stop) {
    out.interrupted = true;
    st.generations = stop.generation;
    st.simulations = cache.simulations();
    st.distinct_points = cache.size();
    st.wall_s = elapsed_s();
    say(fmt::format("stopped after generation {}; checkpoint {}", stop.generation, checkpoint_path.string()));
    return out;
  }
  const opt::MooResult& r = out.result;
  st.evaluations = r.evaluations;
  st.local_search_evaluations = r.local_search_evaluations;
  st.simulations = cache.simulations();
  st.cache_hits = cache.hits();
  st.distinct_points = cache.size();
  for (const auto& [x, e] : cache.entries()) {
    if (!e.ok) out.failed.push_back({x, e.failure});
  }
  st.generations = r.generations;
  st.failures = r.failures;
  st.stop_reason = r.stop_reason;

  // Re-simulate the final set with every criterion (the search only kept D and tsyn).
  std::vector<opt::Vector> xs;
  for (const opt::Individual& i : r.front) xs.push_back(i.x);
  say(fmt::format("{} ({}): re-simulating the final set of {} for all criteria", r.stop_reason, s.algorithm,
                  xs.size()));
  const ShiftCriteriaProblem criteria(params, s.shift, shift.pre_shift());
  opt::BatchEvaluator criteria_evaluator(criteria, s.threads);
  const std::vector<opt::Evaluation> ev = criteria_evaluator.evaluate(xs);
  st.final_simulations = xs.size();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!ev[i].ok) continue;  // a failed shift (scored worst) is no Pareto point
    const opt::Vector& f = ev[i].objectives;
    out.pareto.push_back({xs[i][0], xs[i][1], xs[i][2], f[0], f[1], f[2], f[3], f[4], f[5]});
  }
  if (out.pareto.empty()) {
    throw std::runtime_error("optimize: no shift of the final set completed (" +
                             (ev.empty() ? std::string("empty front") : ev.front().failure) + ")");
  }
  std::stable_sort(out.pareto.begin(), out.pareto.end(), [](const ShiftPoint& a, const ShiftPoint& b) {
    return a.tsyn_ms < b.tsyn_ms || (a.tsyn_ms == b.tsyn_ms && a.D_m_s3 < b.D_m_s3);
  });
  std::vector<opt::Vector> f;
  for (const ShiftPoint& p : out.pareto) f.push_back({p.D_m_s3, p.tsyn_ms});
  out.picks = opt::pick_front(f);
  st.wall_s = elapsed_s();
  // The finished checkpoint: a later --resume reproduces the result without simulating.
  write_file_atomically(
      checkpoint_path,
      checkpoint_json(s, cache, r.generations, r.evaluations, st.wall_s_before_resume + st.wall_s).dump());
  return out;
}

std::string format_pareto_csv(const OptimizeOutcome& o) {
  std::string s = std::string(kPointHeader) + ",pick\n";
  for (std::size_t i = 0; i < o.pareto.size(); ++i) s += point_fields(o.pareto[i]) + "," + pick_name(o.picks, i) + "\n";
  return s;
}

std::string format_picks_csv(const OptimizeOutcome& o) {
  std::string s = std::string("pick,") + kPointHeader + "\n";
  s += "comfort," + point_fields(o.pareto[o.picks.comfort]) + "\n";
  s += "middle," + point_fields(o.pareto[o.picks.middle]) + "\n";
  s += "sport," + point_fields(o.pareto[o.picks.sport]) + "\n";
  return s;
}

std::string format_generations_csv(const opt::MooResult& r) {
  std::string s = "generation,evaluations,coverage,t1_ms,t2_ms,t3_ms,D_m_s3,tsyn_ms\n";
  for (const opt::GenerationRecord& g : r.history) {
    for (const opt::Individual& i : g.front) {
      s += std::to_string(g.generation) + "," + std::to_string(g.evaluations) + "," + format_double_exact(g.coverage) +
           "," + format_double_exact(i.x[0]) + "," + format_double_exact(i.x[1]) + "," + format_double_exact(i.x[2]) +
           "," + format_double_exact(i.f[0]) + "," + format_double_exact(i.f[1]) + "\n";
    }
  }
  return s;
}

std::string format_failures_csv(const OptimizeOutcome& o) {
  std::string s = "t1_ms,t2_ms,t3_ms,cause\n";
  for (const FailedShift& f : o.failed) {
    s += format_double_exact(f.x[0]) + "," + format_double_exact(f.x[1]) + "," + format_double_exact(f.x[2]) + "," +
         csv_quoted_text(f.cause) + "\n";
  }
  return s;
}

void write_optimize_outputs(const std::filesystem::path& out_dir, const OptimizeOutcome& o, const OptimizeSettings& s,
                            const std::string& config_text) {
  const OptimizeStats& st = o.stats;
  nlohmann::json j;
  j["algorithm"] = s.algorithm;
  j["seed"] = s.seed;
  j["settings"] = s.fingerprint();
  j["threads"] = st.threads;
  j["evaluations"] = st.evaluations;
  j["local_search_evaluations"] = st.local_search_evaluations;
  j["simulations"] = st.simulations;
  j["cache_hits"] = st.cache_hits;
  j["checkpoint_entries"] = st.checkpoint_entries;
  j["distinct_points"] = st.distinct_points;
  j["final_set_simulations"] = st.final_simulations;
  j["generations"] = st.generations;
  j["failures"] = st.failures;
  j["failed_points"] = o.failed.size();
  j["stop_reason"] = st.stop_reason;
  j["wall_s"] = st.wall_s;
  j["wall_s_before_resume"] = st.wall_s_before_resume;
  j["resumed"] = st.resumed;
  j["pareto_points"] = o.pareto.size();
  j["pick_rule"] = opt::kFrontPickRule;
  j["knee_distance"] = o.picks.knee_distance;
  j["picks"] = {{"comfort", point_json(o.pareto[o.picks.comfort])},
                {"middle", point_json(o.pareto[o.picks.middle])},
                {"sport", point_json(o.pareto[o.picks.sport])}};

  std::string sum = fmt::format("amtcal-calib optimize: {} seed {}, {}\n", s.algorithm, s.seed, s.fingerprint());
  sum += fmt::format("stopped by: {}; {} generations; {} evaluations ({} in local search); {} SiL shifts simulated",
                     st.stop_reason, st.generations, st.evaluations, st.local_search_evaluations, st.simulations);
  sum += fmt::format(", {} answered from the cache (repeated points", st.cache_hits);
  sum += st.resumed ? fmt::format(" and the checkpoint's {} recorded ones)", st.checkpoint_entries) : std::string(")");
  sum += fmt::format(
      ", {} more to re-simulate the final set; {} evaluations of {} distinct points failed "
      "(failures.csv)\n",
      st.final_simulations, st.failures, o.failed.size());
  sum += fmt::format("wall time {:.1f} s on {} threads", st.wall_s, st.threads);
  if (st.resumed) sum += fmt::format(" (+ {:.1f} s before the resume)", st.wall_s_before_resume);
  sum += fmt::format("\nfinal Pareto set: {} points\npick rule: {}\n", o.pareto.size(), opt::kFrontPickRule);
  for (const char* role : {"comfort", "middle", "sport"}) {
    const std::size_t i = std::string(role) == "comfort"  ? o.picks.comfort
                          : std::string(role) == "middle" ? o.picks.middle
                                                          : o.picks.sport;
    const ShiftPoint& p = o.pareto[i];
    sum += fmt::format(
        "{:<8} t = ({:.0f}, {:.0f}, {:.0f}) ms: D {:.2f} m/s^3, tsyn {:.1f} ms, jpos {:.2f} m/s^3, "
        "apos {:.3f} m/s^2, jneg {:.2f} m/s^3, Wear {:.3f} J\n",
        role, p.t1_ms, p.t2_ms, p.t3_ms, p.D_m_s3, p.tsyn_ms, p.jpos_m_s3, p.apos_m_s2, p.jneg_m_s3, p.wear_J);
  }
  sum += fmt::format("knee distance (normalized): {:.4f}\n", o.picks.knee_distance);

  // One set: pareto, picks and summary always of the same run; checkpoint.json is carried over.
  OutputSet out(out_dir, {"pareto.csv", "picks.csv", "generations.csv", "failures.csv", "run.json", "summary.txt",
                          "config.toml"});
  out.write("pareto.csv", format_pareto_csv(o));
  out.write("picks.csv", format_picks_csv(o));
  out.write("generations.csv", format_generations_csv(o.result));
  out.write("failures.csv", format_failures_csv(o));
  out.write("run.json", j.dump(2) + "\n");
  out.write("summary.txt", sum);
  out.write("config.toml", config_text);
  out.commit();
}

}  // namespace amtcal::calib::jobs
