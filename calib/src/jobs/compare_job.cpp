#include "amtcal/calib/jobs/compare_job.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <map>

#include "amtcal/calib/atomic_file.hpp"
#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/parse_number.hpp"

namespace amtcal::calib::jobs {
namespace {

std::vector<std::string> algorithm_keys() {
  using opt::MooAlgorithm;
  std::vector<std::string> keys;
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm, MooAlgorithm::mlia_nlopt_bobyqa, MooAlgorithm::mlia_nlopt_praxis}) {
    keys.push_back(opt::algorithm_key(a));
  }
  return keys;
}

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

}  // namespace

CompareSettings read_compare_settings(ConfigFile& config) {
  ConfigTable& root = config.root();
  ConfigTable t = root.table("compare");
  CompareSettings s;
  s.problems = t.strings("problems", opt::benchmark_names(), 1, 16);
  s.algorithms = t.strings("algorithms", algorithm_keys(), 1, 16);
  for (std::int64_t seed : t.integers("seeds", 0, INT64_MAX, 1, 1000)) s.seeds.push_back(static_cast<std::uint64_t>(seed));
  s.population = static_cast<std::size_t>(t.integer_or("population", 100, 4, 100000));
  s.mutation = t.string_or("mutation", "one-over-n", {"one-over-n", "table-5.1"});
  s.threads = static_cast<unsigned>(t.integer_or("threads", 0, 0, 256));
  const std::int64_t evaluations = t.integer_or("equal_evaluations", 0, 0, 100000000);
  const std::int64_t generations = t.integer_or("equal_generations", 0, 0, 100000);
  if (evaluations == 0 && generations == 0) {
    t.fail("equal_evaluations", "set equal_evaluations and/or equal_generations (both 0 means no budget)");
  }
  if (evaluations > 0) s.budgets.push_back({"evaluations", static_cast<std::uint64_t>(evaluations)});
  if (generations > 0) s.budgets.push_back({"generations", static_cast<std::uint64_t>(generations)});
  t.finish();
  root.finish();
  return s;
}

CompareOutcome run_compare(const CompareSettings& s, const std::function<void(const std::string&)>& progress) {
  CompareOutcome out;
  const opt::MutationPreset preset =
      (s.mutation == "table-5.1") ? opt::MutationPreset::table_5_1 : opt::MutationPreset::one_over_n;
  std::string& sum = out.summary;
  sum += "amtcal-calib compare: median [min, max] over seeds";
  for (std::uint64_t seed : s.seeds) sum += " " + std::to_string(seed);
  sum += "\nhypervolume reference point: 1.1 in every objective; HV* = hypervolume of the analytic front;\n";
  sum += "convergence (eq. 5.18) against the non-dominated set of all runs of that problem and budget;\n";
  sum += "coverage (eq. 5.16): share of the other algorithms' final points this run's front weakly dominates.\n";
  for (const std::string& problem : s.problems) {
    const opt::BenchmarkProblem bp = opt::make_benchmark(problem);
    const std::vector<opt::Vector> analytic = bp.sample_front(1000);
    opt::BatchEvaluator evaluator(*bp.problem, s.threads);
    for (const CompareBudget& budget : s.budgets) {
      std::vector<opt::ComparisonRun> runs;
      for (const std::string& key : s.algorithms) {
        for (std::uint64_t seed : s.seeds) {
          opt::RunControl rc;
          rc.seed = seed;
          rc.max_evaluations = budget.kind == "evaluations" ? budget.value : 0;
          rc.max_generations = budget.kind == "generations" ? budget.value : 0;
          rc.record_history = false;
          const auto t0 = std::chrono::steady_clock::now();
          opt::MooResult r = opt::run_moo(opt::parse_algorithm(key), evaluator, s.population, preset, rc);
          const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (progress) {
            progress(fmt::format("{} {} seed {} ({}): {} evaluations, {} generations, {:.2f} s", problem, key, seed,
                                 budget.label(), r.evaluations, r.generations, wall_s));
          }
          runs.push_back({problem, seed, std::move(r), wall_s});
        }
      }
      const std::vector<opt::ComparisonRow> rows = opt::score_runs(runs, bp.reference_point, analytic);
      const std::size_t first = out.records.size();
      for (std::size_t i = 0; i < rows.size(); ++i) {
        out.records.push_back({budget.label(), rows[i], runs[i].result.generations,
                               rows[i].hypervolume / bp.optimal_hypervolume});
      }
      sum += fmt::format("\n{} at equal {} ({}), HV* = {:.6f}\n", problem, budget.kind, budget.label(),
                         bp.optimal_hypervolume);
      sum += fmt::format("{:<18} {:<30} {:<30} {:<30} {:<22} {:<26} {}\n", "algorithm", "HV/HV*", "IGD", "convergence",
                         "coverage", "evaluations", "wall s");
      std::vector<std::string> names;  // display names in run order
      for (std::size_t i = first; i < out.records.size(); ++i) {
        if (std::find(names.begin(), names.end(), out.records[i].row.algorithm) == names.end()) {
          names.push_back(out.records[i].row.algorithm);
        }
      }
      for (const std::string& name : names) {
        std::vector<double> hv, igd, conv, cov, evals, wall;
        for (std::size_t i = first; i < out.records.size(); ++i) {
          const CompareRecord& r = out.records[i];
          if (r.row.algorithm != name) continue;
          hv.push_back(r.hv_fraction);
          igd.push_back(r.row.igd);
          conv.push_back(r.row.convergence);
          cov.push_back(r.row.coverage);
          evals.push_back(static_cast<double>(r.row.evaluations));
          wall.push_back(r.row.wall_s);
        }
        sum += fmt::format("{:<18} {:<30} {:<30} {:<30} {:<22} {:<26} {}\n", name, cell(spread(hv), "{:.4f}"),
                           cell(spread(igd), "{:.4f}"), cell(spread(conv), "{:.4f}"), cell(spread(cov), "{:.2f}"),
                           cell(spread(evals), "{:.0f}"), cell(spread(wall), "{:.2f}"));
      }
    }
  }
  return out;
}

std::string format_compare_csv(const std::vector<CompareRecord>& records) {
  std::string s = "algorithm,problem,seed,evaluations,hypervolume,igd,convergence,coverage,wall_s,budget,generations,hv_fraction\n";
  for (const CompareRecord& r : records) {
    const opt::ComparisonRow& w = r.row;
    s += w.algorithm + "," + w.problem + "," + std::to_string(w.seed) + "," + std::to_string(w.evaluations) + "," +
         format_double_exact(w.hypervolume) + "," + format_double_exact(w.igd) + "," +
         format_double_exact(w.convergence) + "," + format_double_exact(w.coverage) + "," +
         fmt::format("{:.3f}", w.wall_s) + "," + r.budget + "," + std::to_string(r.generations) + "," +
         format_double_exact(r.hv_fraction) + "\n";
  }
  return s;
}

void write_compare_outputs(const std::filesystem::path& out_dir, const CompareOutcome& outcome,
                           const std::string& config_text) {
  std::filesystem::create_directories(out_dir);
  write_file_atomically(out_dir / "compare.csv", format_compare_csv(outcome.records));
  write_file_atomically(out_dir / "summary.txt", outcome.summary);
  write_file_atomically(out_dir / "config.toml", config_text);
}

}  // namespace amtcal::calib::jobs
