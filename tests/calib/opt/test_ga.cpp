// The whole GA (thesis §3.3.1) on test functions with known optima, its determinism across
// thread counts, its history and progress reports.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "amtcal/calib/opt/ga.hpp"
#include "amtcal/calib/opt/single_objective_test_functions.hpp"

using namespace amtcal::calib::opt;

namespace {

GeneLayout cube(std::size_t dimension, double lo, double hi, double precision) {
  GeneLayout layout;
  for (std::size_t i = 0; i < dimension; ++i) layout.add(Gene::real("x" + std::to_string(i), lo, hi, precision));
  return layout;
}

FunctionProblem problem_on(const char* name, const GeneLayout& layout, FunctionProblem::Function f) {
  return FunctionProblem(name, layout.bounds(), 1, f);
}

/// How many of the seeds 1..10 find the optimum to within the precision eps = 0.01 in every
/// coordinate. Checks on the way that the reported best is consistent (decode, objective, F).
int runs_finding_optimum(FunctionProblem::Function f, std::size_t dimension, double lo, double hi,
                         GaSettings settings) {
  const double eps = 0.01;
  const GeneLayout layout = cube(dimension, lo, hi, eps);
  const FunctionProblem problem = problem_on("test function", layout, f);
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    settings.seed = seed;
    BatchEvaluator be(problem, 1);
    const GaResult r = run_ga(be, layout, settings);
    EXPECT_EQ(r.best.x, layout.decode(r.best.chromosome));
    EXPECT_EQ(r.best.objective, f(r.best.x)[0]);
    EXPECT_EQ(r.best.fitness, 1.0 / (1.0 + r.best.objective));
    bool within = true;
    for (std::size_t i = 0; i < dimension; ++i)
      within = within && std::fabs(r.best.x[i] - kTestFunctionOptimum[i]) <= eps;
    found += within ? 1 : 0;
  }
  return found;
}

/// Table 3.2's settings with the fuzzy stage's population of 200 (with n = 60 and 30
/// generations the GA ends about 2 % of the range from the optimum, not 0.1 %: docs/GA.md).
GaSettings thesis_settings(std::size_t generations) {
  GaSettings s;
  s.population_size = 200;
  s.max_generations = generations;
  return s;
}

}  // namespace

// The thesis's GA converges prematurely now and then (the population fills with copies of
// the best, and plain binary coding has Hamming cliffs), so these tests count successes over
// 10 seeds. Rates over seeds 1..50 (build/bin/amtcal-ga-study): sphere 48/50, Rastrigin 2-D
// 49/50 (50/50 with distinct survivors), Rastrigin 3-D 49/50.
TEST(Ga, FindsTheOptimumOfAShiftedSphereToThePrecision) {
  EXPECT_GE(runs_finding_optimum(shifted_sphere, 3, -5.0, 5.0, thesis_settings(100)), 8);
}

TEST(Ga, FindsTheGlobalOptimumOfRastriginIn2And3Dimensions) {
  EXPECT_GE(runs_finding_optimum(shifted_rastrigin, 2, -5.12, 5.12, thesis_settings(100)), 8);
  EXPECT_GE(runs_finding_optimum(shifted_rastrigin, 3, -5.12, 5.12, thesis_settings(150)), 8);
}

TEST(Ga, FindsTheGlobalOptimumOfRastriginWithDistinctSurvivors) {
  GaSettings s = thesis_settings(100);
  s.distinct_survivors = true;
  EXPECT_GE(runs_finding_optimum(shifted_rastrigin, 2, -5.12, 5.12, s), 8);
}

TEST(Ga, ResultsAreIdenticalForOneTwoAndFourThreads) {
  const GeneLayout layout = cube(3, -5.12, 5.12, 0.01);
  const FunctionProblem problem = problem_on("rastrigin3", layout, shifted_rastrigin);
  GaSettings s;
  s.population_size = 30;
  s.max_generations = 20;
  s.seed = 99;
  std::vector<GaResult> results;
  for (unsigned threads : {1U, 2U, 4U}) {
    BatchEvaluator be(problem, threads);
    results.push_back(run_ga(be, layout, s));
  }
  for (std::size_t k = 1; k < results.size(); ++k) {
    ASSERT_EQ(results[k].history.size(), results[0].history.size());
    for (std::size_t g = 0; g < results[0].history.size(); ++g) {
      EXPECT_EQ(results[k].history[g].max_fitness, results[0].history[g].max_fitness) << g;
      EXPECT_EQ(results[k].history[g].mean_fitness, results[0].history[g].mean_fitness) << g;
      EXPECT_EQ(results[k].history[g].best_objective, results[0].history[g].best_objective) << g;
      EXPECT_EQ(results[k].history[g].evaluations, results[0].history[g].evaluations) << g;
    }
    EXPECT_EQ(results[k].best.chromosome, results[0].best.chromosome);
    EXPECT_EQ(results[k].best.x, results[0].best.x);
    ASSERT_EQ(results[k].population.size(), results[0].population.size());
    for (std::size_t i = 0; i < results[0].population.size(); ++i) {
      EXPECT_EQ(results[k].population[i].chromosome, results[0].population[i].chromosome) << i;
    }
  }
  // The seed matters: another seed gives another run.
  s.seed = 100;
  BatchEvaluator be(problem, 2);
  EXPECT_NE(run_ga(be, layout, s).history[1].mean_fitness, results[0].history[1].mean_fitness);
}

TEST(Ga, HistoryHasOneEntryPerGenerationWithANonDecreasingMaximum) {
  const GeneLayout layout = cube(2, -5.12, 5.12, 0.01);
  const FunctionProblem problem = problem_on("rastrigin2", layout, shifted_rastrigin);
  GaSettings s;                 // Table 3.2: n = 60, 30 generations, 50 % offspring
  s.reuse_evaluations = false;  // every offspring simulated, as in the thesis
  BatchEvaluator be(problem, 2);
  std::vector<GaProgress> reports;
  const GaResult r = run_ga(be, layout, s, [&](const GaProgress& p) { reports.push_back(p); });
  ASSERT_EQ(r.history.size(), 31U);
  EXPECT_EQ(r.evaluations, 60U + 30U * 30U);
  EXPECT_EQ(be.evaluation_count(), r.evaluations);
  EXPECT_EQ(r.reused_evaluations, 0U);
  EXPECT_EQ(r.population.size(), 60U);
  ASSERT_EQ(reports.size(), r.history.size());
  for (std::size_t g = 0; g < r.history.size(); ++g) {
    const GenerationStats& h = r.history[g];
    EXPECT_EQ(h.generation, g);
    EXPECT_EQ(h.evaluations, 60U + 30U * g);
    EXPECT_LE(h.mean_fitness, h.max_fitness);
    EXPECT_EQ(h.max_fitness, 1.0 / (1.0 + h.best_objective));
    if (g > 0) {
      EXPECT_GE(h.max_fitness, r.history[g - 1].max_fitness) << "truncation lost the best at " << g;
    }
    EXPECT_EQ(reports[g].generation, g);
    EXPECT_EQ(reports[g].max_generations, 30U);
    EXPECT_EQ(reports[g].best_fitness, h.max_fitness);
    EXPECT_EQ(reports[g].mean_fitness, h.mean_fitness);
    EXPECT_EQ(reports[g].evaluations, h.evaluations);
    EXPECT_GE(reports[g].evaluations_per_second, 0.0);
  }
  // The final population is sorted fittest first and its mean is the last history entry's.
  double sum = 0.0;
  for (std::size_t i = 0; i < r.population.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(r.population[i].fitness, r.population[i - 1].fitness);
    }
    sum += r.population[i].fitness;
  }
  EXPECT_DOUBLE_EQ(sum / 60.0, r.history.back().mean_fitness);
  EXPECT_EQ(r.best.fitness, r.history.back().max_fitness);
  EXPECT_GT(r.history.back().mean_fitness, r.history.front().mean_fitness);
}

TEST(Ga, ReusingEarlierEvaluationsChangesOnlyTheEvaluationCount) {
  const GeneLayout layout = cube(2, -5.12, 5.12, 0.01);
  const FunctionProblem problem = problem_on("rastrigin2", layout, shifted_rastrigin);
  GaSettings s;  // Table 3.2
  s.reuse_evaluations = false;
  BatchEvaluator be_all(problem, 2);
  const GaResult all = run_ga(be_all, layout, s);
  s.reuse_evaluations = true;
  BatchEvaluator be_reuse(problem, 2);
  const GaResult reuse = run_ga(be_reuse, layout, s);
  ASSERT_EQ(reuse.history.size(), all.history.size());
  for (std::size_t g = 0; g < all.history.size(); ++g) {
    EXPECT_EQ(reuse.history[g].max_fitness, all.history[g].max_fitness) << g;
    EXPECT_EQ(reuse.history[g].mean_fitness, all.history[g].mean_fitness) << g;
  }
  for (std::size_t i = 0; i < all.population.size(); ++i) {
    EXPECT_EQ(reuse.population[i].chromosome, all.population[i].chromosome) << i;
  }
  // Copies of parents (no crossover, no mutation) and repeated children are not simulated.
  EXPECT_GT(reuse.reused_evaluations, 0U);
  EXPECT_EQ(reuse.evaluations + reuse.reused_evaluations, all.evaluations);
  EXPECT_EQ(be_reuse.evaluation_count(), reuse.evaluations);
  EXPECT_EQ(reuse.history.back().evaluations, reuse.evaluations);
}

TEST(Ga, GivenInitialIndividualsSeedThePopulationAndAreNeverLost) {
  const GeneLayout layout = cube(3, -5.0, 5.0, 0.01);
  const FunctionProblem problem = problem_on("sphere3", layout, shifted_sphere);
  GaSettings s;
  s.population_size = 10;
  s.max_generations = 2;
  BatchEvaluator be(problem, 1);
  const Vector known(kTestFunctionOptimum, kTestFunctionOptimum + 3);
  const GaResult r = run_ga(be, layout, s, {}, {known});
  // The nearest grid point to the optimum is the best possible individual.
  EXPECT_EQ(r.best.chromosome, layout.encode(known));
  EXPECT_EQ(r.history.front().best_objective, r.best.objective);
}

TEST(Ga, FailedEvaluationsAreScoredAsWorstAndTheRunCompletes) {
  const GeneLayout layout = cube(2, -5.0, 5.0, 0.01);
  const FunctionProblem problem("half fails", layout.bounds(), 1, [](const Vector& x) {
    if (x[0] < 0.0) throw std::runtime_error("simulated SiL divergence");
    return shifted_sphere(x);
  });
  GaSettings s;
  s.population_size = 20;
  s.max_generations = 10;
  BatchEvaluator be(problem, 2);
  const GaResult r = run_ga(be, layout, s);
  EXPECT_GT(r.failed_evaluations, 0U);
  EXPECT_EQ(r.failed_evaluations, be.failures().size());
  EXPECT_TRUE(r.best.ok);
  EXPECT_GE(r.best.x[0], 0.0);
  for (const GaIndividual& ind : r.population) {
    if (!ind.ok) {
      EXPECT_EQ(ind.objective, problem.worst_objectives()[0]);
    }
  }
}

TEST(Ga, NegativeObjectivesAreRejectedBecauseEquation321NeedsANonNegativeError) {
  const GeneLayout layout = cube(1, -1.0, 1.0, 0.1);
  const FunctionProblem problem("negative", layout.bounds(), 1, [](const Vector& x) { return Vector{x[0]}; });
  BatchEvaluator be(problem, 1);
  GaSettings s;
  s.population_size = 10;
  EXPECT_THROW(run_ga(be, layout, s), std::domain_error);
}
