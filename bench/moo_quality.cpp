// amtcal-moo-quality: the multi-objective algorithms on a benchmark problem at equal
// evaluation budgets (or equal generations), several seeds: one CSV row per run and a
// summary with median, min and max per algorithm. Hypervolume reference: 1.1 per objective.
//
//   amtcal-moo-quality --problem zdt1 --evaluations 10000 --population 100 --seeds 3
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>

#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/opt/moo_comparison.hpp"

using namespace amtcal::calib::opt;

namespace {
struct Spread {
  double median, min, max;
};
Spread spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, v.front(), v.back()};
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Multi-objective algorithms on a benchmark problem, several seeds"};
  std::string problem_name = "zdt1";
  std::uint64_t evaluations = 10000;
  std::size_t generations = 0;
  std::size_t population = 100;
  std::uint64_t seeds = 3;
  unsigned threads = 1;
  std::string mutation = "one-over-n";
  std::string algorithms = "nsga2,spea2,nnia,mlia-original,mlia-gp-hm";
  app.add_option("--problem", problem_name, "zdt1, zdt2, zdt3, zdt4, zdt6, dtlz2, zdt1-3");
  app.add_option("--evaluations", evaluations, "evaluation budget per run (0 = none)");
  app.add_option("--generations", generations, "generation limit per run (0 = none)");
  app.add_option("--population", population, "population = nD = nC = archive; nA = population/5");
  app.add_option("--seeds", seeds, "seeds 1..N");
  app.add_option("--threads", threads, "evaluation threads");
  app.add_option("--mutation", mutation, "NSGA-II/SPEA2 mutation rate: table-5.1 (0.1) or one-over-n");
  app.add_option("--algorithms", algorithms, "comma-separated algorithm keys");
  CLI11_PARSE(app, argc, argv);
  try {
    const BenchmarkProblem bp = make_benchmark(problem_name);
    BatchEvaluator evaluator(*bp.problem, threads);
    const MutationPreset preset = mutation == "table-5.1" ? MutationPreset::table_5_1 : MutationPreset::one_over_n;
    std::vector<MooAlgorithm> algos;
    std::stringstream list(algorithms);
    for (std::string key; std::getline(list, key, ',');) algos.push_back(parse_algorithm(key));
    std::vector<ComparisonRun> runs;
    for (MooAlgorithm a : algos) {
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        RunControl rc;
        rc.seed = seed;
        rc.max_evaluations = evaluations;
        rc.max_generations = generations;
        rc.record_history = false;
        const auto t0 = std::chrono::steady_clock::now();
        MooResult r = run_moo(a, evaluator, population, preset, rc);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        runs.push_back({problem_name, seed, std::move(r), wall});
      }
    }
    const std::vector<ComparisonRow> rows = score_runs(runs, bp.reference_point, bp.sample_front(1000));
    std::printf(
        "algorithm,problem,seed,evaluations,generations,hypervolume,hv_fraction,igd,convergence,coverage,wall_s\n");
    std::map<std::string, std::vector<const ComparisonRow*>> by_algorithm;
    std::vector<std::string> order;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const ComparisonRow& r = rows[i];
      std::printf("%s,%s,%llu,%llu,%zu,%.5f,%.4f,%.5f,%.5f,%.3f,%.3f\n", r.algorithm.c_str(), r.problem.c_str(),
                  static_cast<unsigned long long>(r.seed), static_cast<unsigned long long>(r.evaluations),
                  runs[i].result.generations, r.hypervolume, r.hypervolume / bp.optimal_hypervolume, r.igd,
                  r.convergence, r.coverage, r.wall_s);
      if (by_algorithm[r.algorithm].empty()) order.push_back(r.algorithm);
      by_algorithm[r.algorithm].push_back(&r);
    }
    std::printf("\n%s, %s, reference point 1.1 per objective, HV* %.5f; median [min, max] over %llu seeds\n",
                problem_name.c_str(),
                evaluations != 0 ? ("budget " + std::to_string(evaluations) + " evaluations").c_str()
                                 : ("limit " + std::to_string(generations) + " generations").c_str(),
                bp.optimal_hypervolume, static_cast<unsigned long long>(seeds));
    std::printf("%-28s %-26s %-26s %-26s %s\n", "algorithm", "HV/HV*", "IGD", "convergence", "evaluations");
    for (const std::string& name : order) {
      std::vector<double> hv, ig, cv, ev;
      for (const ComparisonRow* r : by_algorithm[name]) {
        hv.push_back(r->hypervolume / bp.optimal_hypervolume);
        ig.push_back(r->igd);
        cv.push_back(r->convergence);
        ev.push_back(static_cast<double>(r->evaluations));
      }
      const Spread h = spread(hv), i = spread(ig), c = spread(cv), e = spread(ev);
      std::printf("%-28s %.4f [%.4f, %.4f]    %.4f [%.4f, %.4f]    %.4f [%.4f, %.4f]    %.0f [%.0f, %.0f]\n",
                  name.c_str(), h.median, h.min, h.max, i.median, i.min, i.max, c.median, c.min, c.max, e.median, e.min,
                  e.max);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "amtcal-moo-quality: %s\n", e.what());
    return 2;
  }
  return 0;
}
