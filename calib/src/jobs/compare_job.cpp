#include "amtcal/calib/jobs/compare_job.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <map>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/hypervolume.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/opt/moo_evaluation_cache.hpp"
#include "amtcal/calib/opt/pareto_archive.hpp"
#include "amtcal/calib/problems/shift_problem.hpp"

namespace amtcal::calib::jobs {
namespace {

struct Spread {
  double median, min, max;
};

Spread spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = (n % 2 == 1) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, v.front(), v.back()};
}

std::string cell(const Spread& s, const char* format) {
  return fmt::format(fmt::runtime(format), s.median) + " [" + fmt::format(fmt::runtime(format), s.min) + ", " +
         fmt::format(fmt::runtime(format), s.max) + "]";
}

std::vector<std::string> problem_names() {
  std::vector<std::string> names = opt::benchmark_names();
  names.emplace_back(kShiftProblemName);
  return names;
}

/// What a comparison needs of a problem. Benchmarks have an analytic front (IGD and HV*
/// from it); the shift problem has none: both are taken against P*, the non-dominated set of
/// all runs at that budget. The shift problem runs on the whole-ms grid, each run with its
/// own evaluation cache (repeated grid points are not simulated twice within a run; runs
/// share nothing, so wall times compare).
struct ComparedProblem {
  std::unique_ptr<opt::Problem> problem;
  opt::Vector reference_point;
  std::vector<opt::Vector> analytic;  ///< empty for the shift problem
  double optimal_hypervolume = 0.0;   ///< 0 for the shift problem
  opt::Vector decision_step;
  bool cached = false;
};

ComparedProblem make_compared(const std::string& name, const CompareSettings& s) {
  ComparedProblem c;
  if (name == kShiftProblemName) {
    c.problem = std::make_unique<opt::ShiftProblem>(plant::lupo_amt_parameters(), s.shift.setup, s.shift.run);
    c.reference_point = kShiftReferencePoint;
    c.decision_step = {1.0};
    c.cached = true;
    return c;
  }
  opt::BenchmarkProblem bp = opt::make_benchmark(name);
  c.analytic = bp.sample_front(1000);
  c.reference_point = bp.reference_point;
  c.optimal_hypervolume = bp.optimal_hypervolume;
  c.problem = std::move(bp.problem);
  return c;
}

std::string reference_text(const opt::Vector& r) {
  std::string s = "(";
  for (std::size_t i = 0; i < r.size(); ++i) s += (i ? ", " : "") + fmt::format("{:g}", r[i]);
  return s + ")";
}

}  // namespace

CompareSettings read_compare_settings(ConfigFile& config) {
  ConfigTable& root = config.root();
  ConfigTable t = root.table("compare");
  CompareSettings s;
  s.problems = t.strings("problems", problem_names(), 1, 16);
  s.algorithms = t.strings("algorithms", opt::algorithm_keys(), 1, 16);
  for (std::int64_t seed : t.integers("seeds", 0, INT64_MAX, 1, 1000))
    s.seeds.push_back(static_cast<std::uint64_t>(seed));
  s.population = static_cast<std::size_t>(t.integer_or("population", static_cast<std::int64_t>(s.population),
                                                       opt::kMinMooPopulation, opt::kMaxMooPopulation));
  s.mutation = t.string_or("mutation", "one-over-n", opt::mutation_preset_keys());
  for (const std::string& key : s.algorithms) {
    const std::string why =
        opt::moo_settings_error(opt::parse_algorithm(key), s.population, opt::parse_mutation_preset(s.mutation));
    if (!why.empty()) t.fail("population", why);
  }
  s.threads = static_cast<unsigned>(t.integer_or("threads", 0, 0, 256));
  const std::int64_t evaluations = t.integer_or("equal_evaluations", 0, 0, opt::kMaxMooEvaluations);
  const std::int64_t simulations = t.integer_or("equal_simulations", 0, 0, opt::kMaxMooEvaluations);
  const std::int64_t generations = t.integer_or("equal_generations", 0, 0, opt::kMaxMooGenerations);
  if (evaluations == 0 && simulations == 0 && generations == 0) {
    t.fail("equal_evaluations",
           "set equal_evaluations, equal_simulations and/or equal_generations (all 0 means no budget)");
  }
  if (evaluations > 0) s.budgets.push_back({"evaluations", static_cast<std::uint64_t>(evaluations)});
  if (simulations > 0) s.budgets.push_back({"simulations", static_cast<std::uint64_t>(simulations)});
  if (generations > 0) s.budgets.push_back({"generations", static_cast<std::uint64_t>(generations)});
  t.finish();
  s.shift = read_shift_job_config(config);
  root.finish();
  return s;
}

CompareOutcome run_compare(const CompareSettings& s, const std::function<void(const std::string&)>& progress) {
  CompareOutcome out;
  const opt::MutationPreset preset = opt::parse_mutation_preset(s.mutation);
  std::string& sum = out.summary;
  sum += "amtcal-calib compare: median [min, max] over seeds";
  for (std::uint64_t seed : s.seeds) sum += " " + std::to_string(seed);
  sum += "\nhypervolume reference point: 1.1 in every objective for the benchmarks, (D, tsyn) = " +
         reference_text(kShiftReferencePoint) + " (m/s^3, ms) for sil-shift;\n";
  sum += "HV* = hypervolume of the analytic front (benchmarks) or of P*, the non-dominated set of all runs at that\n";
  sum += "budget (sil-shift, which has no analytic front; its IGD is against P* as well);\n";
  sum += "convergence (eq. 5.18) against the non-dominated set of all runs of that problem and budget;\n";
  sum += "coverage (eq. 5.16): share of the other algorithms' final points this run's front weakly dominates.\n";
  sum += "'equal evaluations' runs every algorithm to the same evaluation count (local search included);\n";
  sum += "'equal simulations' to the same count of distinct points simulated (repeats of a point are free);\n";
  sum += "'equal generations' to the same generation count, where the MLIAs spend more evaluations.\n";
  for (const std::string& problem : s.problems) {
    const ComparedProblem cp = make_compared(problem, s);
    for (const CompareBudget& budget : s.budgets) {
      std::vector<opt::ComparisonRun> runs;
      for (const std::string& key : s.algorithms) {
        for (std::uint64_t seed : s.seeds) {
          opt::RunControl rc;
          rc.seed = seed;
          rc.max_evaluations = budget.kind == "evaluations" ? budget.value : 0;
          rc.max_simulations = budget.kind == "simulations" ? budget.value : 0;
          rc.max_generations = budget.kind == "generations" ? budget.value : 0;
          rc.decision_step = cp.decision_step;
          rc.record_history = false;
          const auto t0 = std::chrono::steady_clock::now();
          opt::EvaluationCache cache;
          const opt::CachedProblem cached(*cp.problem, cache);
          opt::BatchEvaluator evaluator(cp.cached ? static_cast<const opt::Problem&>(cached) : *cp.problem, s.threads);
          opt::MooResult r = opt::run_moo(opt::parse_algorithm(key), evaluator, s.population, preset, rc);
          const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (progress) {
            progress(fmt::format("{} {} seed {} ({}): {} evaluations ({} distinct points), {} generations, {:.2f} s",
                                 problem, key, seed, budget.label(), r.evaluations, r.simulations, r.generations,
                                 wall_s));
          }
          runs.push_back({problem, seed, std::move(r), wall_s});
        }
      }
      std::vector<opt::Vector> reference_front = cp.analytic;
      double optimal_hypervolume = cp.optimal_hypervolume;
      if (reference_front.empty()) {  // no analytic front: P* of all runs at this budget
        std::vector<std::vector<opt::Vector>> fronts;
        for (const opt::ComparisonRun& run : runs) fronts.push_back(opt::objectives_of(run.result.front));
        reference_front = opt::combined_front(fronts);
        optimal_hypervolume = opt::hypervolume(reference_front, cp.reference_point);
      }
      const std::vector<opt::ComparisonRow> rows = opt::score_runs(runs, cp.reference_point, reference_front);
      const std::size_t first = out.records.size();
      for (std::size_t i = 0; i < rows.size(); ++i) {
        out.records.push_back({budget.label(), rows[i], runs[i].result.generations,
                               optimal_hypervolume > 0.0 ? rows[i].hypervolume / optimal_hypervolume : 0.0});
      }
      sum += fmt::format("\n{} at equal {} ({}), HV* = {:.6g}{}, reference point {}\n", problem, budget.kind,
                         budget.label(), optimal_hypervolume, cp.analytic.empty() ? " (of P*)" : "",
                         reference_text(cp.reference_point));
      sum += fmt::format("{:<27} {:<30} {:<30} {:<30} {:<22} {:<26} {:<26} {}\n", "algorithm", "HV/HV*", "IGD",
                         "convergence", "coverage", "evaluations", "simulations", "wall s");
      std::vector<std::string> names;  // display names in run order
      for (std::size_t i = first; i < out.records.size(); ++i) {
        if (std::find(names.begin(), names.end(), out.records[i].row.algorithm) == names.end()) {
          names.push_back(out.records[i].row.algorithm);
        }
      }
      for (const std::string& name : names) {
        std::vector<double> hv, igd, conv, cov, evals, sims, wall;
        for (std::size_t i = first; i < out.records.size(); ++i) {
          const CompareRecord& r = out.records[i];
          if (r.row.algorithm != name) continue;
          hv.push_back(r.hv_fraction);
          igd.push_back(r.row.igd);
          conv.push_back(r.row.convergence);
          cov.push_back(r.row.coverage);
          evals.push_back(static_cast<double>(r.row.evaluations));
          sims.push_back(static_cast<double>(r.row.simulations));
          wall.push_back(r.row.wall_s);
        }
        sum += fmt::format("{:<27} {:<30} {:<30} {:<30} {:<22} {:<26} {:<26} {}\n", name, cell(spread(hv), "{:.4f}"),
                           cell(spread(igd), "{:.4f}"), cell(spread(conv), "{:.4f}"), cell(spread(cov), "{:.2f}"),
                           cell(spread(evals), "{:.0f}"), cell(spread(sims), "{:.0f}"), cell(spread(wall), "{:.2f}"));
      }
    }
  }
  return out;
}

std::string format_compare_csv(const std::vector<CompareRecord>& records) {
  std::string s =
      "# amtcal-compare 1 (docs/MOO.md)\n"
      "algorithm,problem,seed,evaluations,hypervolume,igd,convergence,coverage,wall_s,budget,generations,hv_fraction,"
      "simulations\n";
  for (const CompareRecord& r : records) {
    const opt::ComparisonRow& w = r.row;
    s += w.algorithm + "," + w.problem + "," + std::to_string(w.seed) + "," + std::to_string(w.evaluations) + "," +
         format_double_exact(w.hypervolume) + "," + format_double_exact(w.igd) + "," +
         format_double_exact(w.convergence) + "," + format_double_exact(w.coverage) + "," +
         fmt::format("{:.3f}", w.wall_s) + "," + r.budget + "," + std::to_string(r.generations) + "," +
         format_double_exact(r.hv_fraction) + "," + std::to_string(w.simulations) + "\n";
  }
  return s;
}

void write_compare_outputs(const std::filesystem::path& out_dir, const CompareOutcome& outcome,
                           const std::string& config_text) {
  OutputSet out(out_dir, {"compare.csv", "summary.txt", "config.toml"});
  out.write("compare.csv", format_compare_csv(outcome.records));
  out.write("summary.txt", outcome.summary);
  out.write("config.toml", config_text);
  out.commit();
}

}  // namespace amtcal::calib::jobs
