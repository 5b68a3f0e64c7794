// build/bin/amtcal-ga-study: the figures of docs/GA.md about the GA's behaviour (not its
// speed, that is amtcal-bench): how often it reaches a known optimum to the precision, how the
// settings the thesis leaves open (bits per mutation, selective pressure) do at Table 3.2's
// budget, and how many evaluations reuse_evaluations saves. Deterministic; about a minute.
// Takes no arguments but --help (any other is a usage error, exit code 2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/constants.hpp"
#include "amtcal/calib/opt/ga.hpp"
#include "amtcal/calib/opt/single_objective_test_functions.hpp"

namespace {

using namespace amtcal::calib::opt;

// A 4-gene stand-in for the SMC stages: 3 x 12 + 13 = 49 bits (Table 3.2).
constexpr double kSmcOptimum[4] = {123.4, 17.3, 301.2, 250.0};

/// Distance to the optimum relative to the range (409.5), like a normalized tracking error.
Vector smc_sphere(const Vector& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += std::pow((x[i] - kSmcOptimum[i]) / 409.5, 2);
  return {std::sqrt(s)};
}

/// Rastrigin-like with a local minimum every 10 % of the range.
Vector smc_rastrigin(const Vector& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double z = (x[i] - kSmcOptimum[i]) / 40.95;
    s += z * z - std::cos(2.0 * amtcal::calib::kPi * z) + 1.0;
  }
  return {s};
}

GeneLayout cube(std::size_t dimension, double lo, double hi) {
  GeneLayout layout;
  for (std::size_t i = 0; i < dimension; ++i) layout.add(Gene::real("x" + std::to_string(i), lo, hi, 0.01));
  return layout;
}

GeneLayout smc_layout() {
  return GeneLayout({Gene::real("c1", 0.0, 409.5, 0.1), Gene::real("c2", 0.0, 409.5, 0.1),
                     Gene::real("lambda", 0.0, 409.5, 0.1), Gene::real("W", 0.0, 819.1, 0.1)});
}

void success_rate(const char* name, FunctionProblem::Function f, std::size_t dimension, std::size_t population,
                  double half_range, std::size_t generations, bool distinct) {
  const GeneLayout layout = cube(dimension, -half_range, half_range);
  const FunctionProblem problem(name, layout.bounds(), 1, f);
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    GaSettings s;
    s.population_size = population;
    s.max_generations = generations;
    s.distinct_survivors = distinct;
    s.seed = seed;
    BatchEvaluator be(problem, 1);
    const GaResult r = run_ga(be, layout, s);
    bool within = true;
    for (std::size_t i = 0; i < dimension; ++i)
      within = within && std::fabs(r.best.x[i] - kTestFunctionOptimum[i]) <= 0.01;
    found += within ? 1 : 0;
  }
  std::printf("%-12s n=%3zu G=%3zu distinct_survivors=%d: within eps=0.01 in %2d/50 seeds\n", name, population,
              generations, distinct ? 1 : 0, found);
}

void budget_quality(const char* name, FunctionProblem::Function f, std::size_t bits_per_mutation, double sp) {
  const GeneLayout layout = smc_layout();
  const FunctionProblem problem(name, layout.bounds(), 1, f);
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    GaSettings s;  // Table 3.2: n = 60, 30 generations
    s.bits_per_mutation = bits_per_mutation;
    s.selective_pressure = sp;
    s.seed = seed;
    BatchEvaluator be(problem, 1);
    best.push_back(run_ga(be, layout, s).best.objective);
  }
  std::sort(best.begin(), best.end());
  double mean = 0.0;
  for (double b : best) mean += b / static_cast<double>(best.size());
  std::printf("%-14s bits_per_mutation=%zu SP=%.1f: best objective over 100 seeds median %.4f mean %.4f\n", name,
              bits_per_mutation, sp, best[50], mean);
}

void reuse(const char* name, const GeneLayout& layout, FunctionProblem::Function f, std::size_t population,
           std::size_t generations) {
  const FunctionProblem problem(name, layout.bounds(), 1, f);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GaSettings s;
    s.population_size = population;
    s.max_generations = generations;
    s.seed = seed;
    BatchEvaluator be(problem, 1);
    const GaResult r = run_ga(be, layout, s);
    std::printf("%-14s n=%zu G=%zu seed %llu: %llu evaluations run, %llu reused\n", name, population, generations,
                static_cast<unsigned long long>(seed), static_cast<unsigned long long>(r.evaluations),
                static_cast<unsigned long long>(r.reused_evaluations));
  }
}

Vector sum_of_indices(const Vector& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return {s};
}

int run_study() {
  std::printf("# Reaching a known optimum (ranges [-5, 5] and [-5.12, 5.12], eps 0.01)\n");
  success_rate("sphere3", shifted_sphere, 3, 200, 5.0, 100, false);
  success_rate("sphere3", shifted_sphere, 3, 200, 5.0, 100, true);
  success_rate("sphere3", shifted_sphere, 3, 40, 5.0, 120, false);
  success_rate("sphere3", shifted_sphere, 3, 40, 5.0, 120, true);
  success_rate("rastrigin2", shifted_rastrigin, 2, 200, 5.12, 100, false);
  success_rate("rastrigin2", shifted_rastrigin, 2, 200, 5.12, 100, true);
  success_rate("rastrigin3", shifted_rastrigin, 3, 200, 5.12, 150, false);
  success_rate("rastrigin3", shifted_rastrigin, 3, 200, 5.12, 150, true);

  std::printf("\n# Table 3.2 budget (n = 60, 30 generations), 4 genes / 49 bits\n");
  for (FunctionProblem::Function f : {smc_sphere, smc_rastrigin}) {
    const char* name = (f == smc_sphere) ? "smc-sphere" : "smc-rastrigin";
    for (std::size_t bits : {1U, 2U, 3U, 5U}) budget_quality(name, f, bits, 1.1);
    budget_quality(name, f, 2, 2.0);
  }

  std::printf("\n# Evaluations saved by reuse_evaluations (Table 3.2 settings)\n");
  reuse("smc-sphere", smc_layout(), smc_sphere, 60, 30);
  reuse("smc-sphere", smc_layout(), smc_sphere, 60, 22);
  GeneLayout rules;
  for (int k = 0; k < 2 * 49; ++k) rules.add(Gene::set_index("rule", 8));
  reuse("rule-table", rules, sum_of_indices, 200, 30);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "amtcal-ga-study: the GA behaviour figures of docs/GA.md (success rates, open settings, reused evaluations); "
      "deterministic, about a minute, no options"};
  return amtcal::calib::cli::run_main(app, argc, argv, run_study);
}
