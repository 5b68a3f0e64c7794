// NSGA-II, SPEA2, NNIA and MLIA (original, GP-HM, NLopt local search) on the benchmark
// problems: quality against the analytic optimum at stated budgets, exact evaluation
// budgets, determinism for any thread count, termination rules, the decision grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/chebyshev.hpp"
#include "amtcal/calib/opt/front_distance_metrics.hpp"
#include "amtcal/calib/opt/hypervolume.hpp"
#include "amtcal/calib/opt/immune_selection.hpp"
#include "amtcal/calib/opt/lamarckian_learning.hpp"
#include "amtcal/calib/opt/mlia.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/opt/moo_evaluation_cache.hpp"
#include "amtcal/calib/opt/nnia.hpp"
#include "amtcal/calib/opt/nsga2.hpp"
#include "amtcal/calib/opt/proportional_cloning.hpp"
#include "amtcal/calib/opt/spea2.hpp"

using namespace amtcal::calib::opt;

namespace {

// Literature-sized runs (population 100, nA 20) with the 1/n mutation rate so that the
// 30-variable benchmarks are solved in small budgets.
MooResult run(MooAlgorithm a, BatchEvaluator& ev, const RunControl& rc, std::size_t pop = 100) {
  return run_moo(a, ev, pop, MutationPreset::one_over_n, rc);
}

RunControl budget(std::uint64_t evaluations, std::uint64_t seed = 1) {
  RunControl rc;
  rc.seed = seed;
  rc.max_generations = 0;
  rc.max_evaluations = evaluations;
  return rc;
}

double hv_fraction(const MooResult& r, const BenchmarkProblem& bp) {
  return hypervolume(objectives_of(r.front), bp.reference_point) / bp.optimal_hypervolume;
}

// A 3-variable bi-objective problem like the shift problem's size: squared distances to two
// points; the Pareto set is the segment between them, the front sqrt(f1) + sqrt(f2) = |a - b|.
Vector two_spheres(const Vector& x) {
  const double a[3] = {0.2, 0.3, 0.4};
  const double b[3] = {0.8, 0.6, 0.4};
  double f1 = 0.0;
  double f2 = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    f1 += (x[j] - a[j]) * (x[j] - a[j]);
    f2 += (x[j] - b[j]) * (x[j] - b[j]);
  }
  return {f1, f2};
}

FunctionProblem two_spheres_problem() { return {"two spheres", {{0, 0, 0}, {1, 1, 1}}, 2, two_spheres}; }

// Its analytic front: f1 = t^2 L^2, f2 = (1 - t)^2 L^2, L^2 = 0.45.
std::vector<Vector> two_spheres_front(std::size_t n) {
  std::vector<Vector> f;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    f.push_back({t * t * 0.45, (1 - t) * (1 - t) * 0.45});
  }
  return f;
}

}  // namespace

// Measured with seed 1 (docs/MOO.md has seeds 1-3): at 10,000 evaluations NSGA-II 0.957,
// SPEA2 0.961, NNIA 0.972 of HV* on ZDT1; MLIA needs more evaluations (its local search
// spends about half of them): at 20,000 MLIA (original) 0.926, MLIA (GP-HM) 0.973.
TEST(MooOnZdt1, PeersReachNinetyFivePercentOfOptimalHypervolumeIn10000Evaluations) {
  const BenchmarkProblem bp = make_benchmark("zdt1");
  EXPECT_NEAR(bp.optimal_hypervolume, 1.21 - 1.0 / 3.0, 1e-12);  // 1.1^2 - ∫0..1 (1 - √f1) df1
  BatchEvaluator ev(*bp.problem, 1);
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia}) {
    const MooResult r = run(a, ev, budget(10000));
    EXPECT_EQ(r.evaluations, 10000U) << r.algorithm;
    EXPECT_GT(hv_fraction(r, bp), 0.95) << r.algorithm;
    EXPECT_LT(igd(objectives_of(r.front), bp.sample_front(500)), 0.03) << r.algorithm;
  }
}

TEST(MooOnZdt1, MliaVariantsReachNinetyPercentOfOptimalHypervolumeIn20000Evaluations) {
  const BenchmarkProblem bp = make_benchmark("zdt1");
  BatchEvaluator ev(*bp.problem, 1);
  for (MooAlgorithm a : {MooAlgorithm::mlia_original, MooAlgorithm::mlia_gp_hm}) {
    const MooResult r = run(a, ev, budget(20000));
    EXPECT_EQ(r.evaluations, 20000U) << r.algorithm;
    EXPECT_GT(r.local_search_evaluations, 5000U) << r.algorithm;  // learning is counted
    EXPECT_LT(r.local_search_evaluations, r.evaluations) << r.algorithm;
    EXPECT_GT(hv_fraction(r, bp), 0.90) << r.algorithm;
  }
}

// ZDT2's concave front is kept in its whole spread only when no evaluation is spent on a copy of
// a parent (one child in 28 at crossover 0.9 and mutation 1/n; a run that evaluates the copies
// ends with a few points near the f1 = 0 end in some seeds, median 0.55 of HV*). 11 seeds at
// 10,000 evaluations give medians of 0.910 and 0.894 of HV* (pymoo 0.6.2's NSGA-II 0.911,
// docs/MOO.md). Seeds 1-3 here: median above 0.85.
TEST(MooOnZdt2, NsgaIIAndSpea2KeepTheConcaveFrontsSpreadIn10000Evaluations) {
  const BenchmarkProblem bp = make_benchmark("zdt2");
  EXPECT_NEAR(bp.optimal_hypervolume, 1.21 - 2.0 / 3.0, 1e-12);  // 1.1^2 - ∫0..1 (1 - f1²) df1
  BatchEvaluator ev(*bp.problem, 1);
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2}) {
    std::vector<double> hv;
    for (std::uint64_t seed : {1, 2, 3}) hv.push_back(hv_fraction(run(a, ev, budget(10000, seed)), bp));
    std::sort(hv.begin(), hv.end());
    EXPECT_GT(hv[1], 0.85) << algorithm_key(a);
  }
}

// Measured with seed 1 at 10,000 evaluations: NSGA-II 0.860, SPEA2 0.904, NNIA 0.880,
// MLIA (original) 0.884, MLIA (GP-HM) 0.870 of HV* = 1.331 - π/6.
TEST(MooOnDtlz2, AllReachEightyThreePercentOfOptimalHypervolumeIn10000Evaluations) {
  const BenchmarkProblem bp = make_benchmark("dtlz2");
  BatchEvaluator ev(*bp.problem, 1);
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm}) {
    const MooResult r = run(a, ev, budget(10000));
    EXPECT_EQ(r.evaluations, 10000U) << r.algorithm;
    EXPECT_GT(hv_fraction(r, bp), 0.83) << r.algorithm;
    EXPECT_LT(igd(objectives_of(r.front), bp.sample_front(500)), 0.1) << r.algorithm;
  }
}

TEST(MooOnThreeVariables, EveryAlgorithmIncludingNloptLocalSearchFindsTheFront) {
  // Table 5.1-like generations (22) with population 40 on a 3-variable problem.
  const FunctionProblem p = two_spheres_problem();
  const std::vector<Vector> front = two_spheres_front(2001);
  const Vector ref{0.5, 0.5};
  const double hv_star = hypervolume(front, ref);
  BatchEvaluator ev(p, 1);
  RunControl rc;
  rc.max_generations = 22;
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm, MooAlgorithm::mlia_nlopt_bobyqa, MooAlgorithm::mlia_nlopt_praxis}) {
    const MooResult r = run(a, ev, rc, 40);
    EXPECT_EQ(r.generations, 22U) << r.algorithm;
    EXPECT_EQ(r.stop_reason, "generation limit");
    EXPECT_EQ(r.history.size(), 23U) << r.algorithm;  // generation 0 (initial) to 22
    EXPECT_GT(hypervolume(objectives_of(r.front), ref) / hv_star, 0.97) << r.algorithm;
  }
}

TEST(MooDeterminism, IdenticalFrontsForOneAndTwoThreadsAndRepeatForASeed) {
  const BenchmarkProblem bp = make_benchmark("zdt1");
  BatchEvaluator one(*bp.problem, 1);
  BatchEvaluator two(*bp.problem, 2);
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm, MooAlgorithm::mlia_nlopt_bobyqa, MooAlgorithm::mlia_nlopt_praxis}) {
    const MooResult r1 = run(a, one, budget(1500, 7), 40);
    const MooResult r2 = run(a, two, budget(1500, 7), 40);
    const MooResult r3 = run(a, one, budget(1500, 8), 40);
    ASSERT_EQ(r1.front.size(), r2.front.size()) << r1.algorithm;
    for (std::size_t i = 0; i < r1.front.size(); ++i) {
      EXPECT_EQ(r1.front[i].x, r2.front[i].x) << r1.algorithm;
      EXPECT_EQ(r1.front[i].f, r2.front[i].f) << r1.algorithm;
    }
    ASSERT_EQ(r1.history.size(), r2.history.size());
    EXPECT_EQ(r1.history.back().evaluations, r2.history.back().evaluations);
    EXPECT_NE(objectives_of(r1.front), objectives_of(r3.front)) << r1.algorithm << ": another seed, another run";
  }
}

TEST(MooTermination, CoverageRuleStopsAtTheFirstTwoSuccessiveValuesAboveThreshold) {
  const FunctionProblem p = two_spheres_problem();
  BatchEvaluator ev(p, 1);
  RunControl rc;
  rc.max_generations = 200;
  rc.coverage_successive = 2;
  rc.coverage_threshold = 0.96;
  rc.decision_step = {0.01};  // a grid, as the thesis's whole milliseconds: fronts stop changing
  std::vector<Progress> seen;
  rc.on_generation = [&](const Progress& pr) { seen.push_back(pr); };
  MliaSettings s;
  s.n_dominant = s.n_clones = 40;
  s.n_active = 8;
  const MooResult r = mlia(ev, s, rc);
  ASSERT_EQ(r.stop_reason, "coverage rule");
  ASSERT_LT(r.generations, 200U);
  ASSERT_EQ(seen.size(), r.history.size());
  const std::size_t n = r.history.size();
  EXPECT_GT(r.history[n - 1].coverage, 0.96);
  EXPECT_GT(r.history[n - 2].coverage, 0.96);
  for (std::size_t g = 0; g + 2 < n; ++g) {
    EXPECT_FALSE(r.history[g].coverage > 0.96 && r.history[g + 1].coverage > 0.96) << g;
  }
  EXPECT_EQ(r.history[0].coverage, -1.0);  // generations 0 and 1 are not compared (§5.1.6)
  EXPECT_EQ(r.history[1].coverage, -1.0);
  for (std::size_t g = 1; g < n; ++g) {
    EXPECT_EQ(seen[g].generation, g);
    EXPECT_GT(seen[g].evaluations, seen[g - 1].evaluations);
  }
}

// Resumed state is checked by snapping its points again: a snapped point must snap to itself
// bit for bit, also where the grid does not end on the upper bound (175 / 0.07 is not whole in
// binary floating point).
TEST(MooDecisionGrid, SnappingASnappedPointGivesTheSamePoint) {
  const Bounds box{{75, 75, 75}, {250, 250, 250}};
  Random rng(2);
  for (double step : {1.0, 0.07, 0.1, 0.3, 7.0, 50.0}) {
    const Vector steps(3, step);
    for (int t = 0; t < 2000; ++t) {
      const Vector x = t == 0 ? Vector{250, 250, 75} : Vector{rng.uniform(70, 255), rng.uniform(75, 250), 250.0};
      const Vector once = snap_to_decision_grid(x, box, steps);
      ASSERT_EQ(snap_to_decision_grid(once, box, steps), once) << step;
      for (std::size_t j = 0; j < 3; ++j) {
        ASSERT_GE(once[j], 75.0);
        ASSERT_LE(once[j], 250.0);
        ASSERT_NEAR(once[j], std::clamp(x[j], 75.0, 250.0), step) << step;  // within a step of the clipped point
      }
    }
  }
}

TEST(MooDecisionGrid, WholeMillisecondGridIsAppliedToEveryEvaluatedPoint) {
  // The shift problem's box and grid: t1, t2, t3 in [75, 250] ms, whole milliseconds.
  const FunctionProblem p("ms box", {{75, 75, 75}, {250, 250, 250}}, 2, [](const Vector& x) -> Vector {
    return {x[0] + x[1] + x[2], (250 - x[0]) * (250 - x[0]) + (250 - x[1]) + (250 - x[2]) * 2};
  });
  BatchEvaluator ev(p, 1);
  RunControl rc;
  rc.max_generations = 5;
  rc.decision_step = {1.0};
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::mlia_gp_hm}) {
    const MooResult r = run(a, ev, rc, 20);
    for (const GenerationRecord& g : r.history) {
      for (const Individual& ind : g.front) {
        for (double v : ind.x) {
          EXPECT_EQ(v, std::round(v)) << r.algorithm;
          EXPECT_GE(v, 75.0);
          EXPECT_LE(v, 250.0);
        }
      }
    }
  }
}

TEST(LamarckianLearning, ImprovesClonesOnTheirChebyshevValueAndCountsEvaluations) {
  const FunctionProblem p = two_spheres_problem();
  BatchEvaluator ev(p, 1);
  RunControl rc;
  rc.max_generations = 1;
  RunContext ctx(ev, rc, "test");
  std::vector<Vector> init;
  for (int i = 0; i < 30; ++i) init.push_back(ctx.random_point());
  const std::vector<Individual> dominant = update_dominant(ctx.evaluate(init), 30);
  const std::vector<Individual> active = select_active(dominant, 6);
  const std::vector<Individual> before = proportional_clones(active, 30);
  // The four methods, and Powell with Fig. 5.7's table taken literally (probe_in_table false).
  for (int variant = 0; variant < 5; ++variant) {
    const LocalSearchMethod m =
        variant == 4 ? LocalSearchMethod::powell
                     : std::vector<LocalSearchMethod>{
                           LocalSearchMethod::hollow_middle, LocalSearchMethod::powell, LocalSearchMethod::nlopt_bobyqa,
                           LocalSearchMethod::nlopt_praxis}[static_cast<std::size_t>(variant)];
    const Vector z = ctx.ideal();  // z* at the start of this learning step
    std::vector<Individual> clones = before;
    LocalSearchSettings s;
    s.method = m;
    s.probe_in_table = variant != 4;
    const std::uint64_t evals_before = ctx.evaluations();
    const std::uint64_t batch_before = ev.evaluation_count();
    const LearningStats st = lamarckian_learning(ctx, clones, active, s);
    EXPECT_EQ(st.evaluations, ctx.evaluations() - evals_before);
    EXPECT_EQ(st.evaluations, ev.evaluation_count() - batch_before);
    std::size_t better = 0;
    for (std::size_t i = 0; i < clones.size(); ++i) {
      const Vector lambda = chebyshev_weights(before[i].f, z, 1e-9);
      const double g0 = chebyshev(before[i].f, lambda, z);
      const double g1 = chebyshev(clones[i].f, lambda, z);
      EXPECT_LE(g1, g0);                                 // never worse: a clone is only replaced by a better point
      EXPECT_EQ(clones[i].f, two_spheres(clones[i].x));  // Lamarckian: x and f belong together
      better += g1 < g0 ? 1 : 0;
    }
    EXPECT_EQ(better, st.improved);
    EXPECT_GT(better, 0U) << variant;
    if (m == LocalSearchMethod::powell || m == LocalSearchMethod::hollow_middle) {
      EXPECT_LE(st.evaluations, clones.size() * (2 + s.max_direction_steps + s.max_interpolations));
    } else {
      EXPECT_LE(st.evaluations, clones.size() * s.nlopt_max_evaluations);
    }
  }
}

TEST(MooAlgorithms, KeysRoundTripAndUnknownKeysAreRejectedWithTheList) {
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm, MooAlgorithm::mlia_nlopt_bobyqa, MooAlgorithm::mlia_nlopt_praxis}) {
    EXPECT_EQ(parse_algorithm(algorithm_key(a)), a);
  }
  EXPECT_EQ(table_5_1_algorithms().size(), 5U);
  try {
    parse_algorithm("moead");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mlia-gp-hm"), std::string::npos);
  }
}

TEST(MooSettings, ValidationNamesTheSettingAndRange) {
  const FunctionProblem p = two_spheres_problem();
  BatchEvaluator ev(p, 1);
  auto message = [&](auto fn) {
    try {
      fn();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  Nsga2Settings n2;
  n2.population = 7;
  EXPECT_NE(message([&] { nsga2(ev, n2, RunControl{}); }).find("population"), std::string::npos);
  NniaSettings nn;
  nn.n_active = 500;
  EXPECT_NE(message([&] { nnia(ev, nn, RunControl{}); }).find("n_active"), std::string::npos);
  MliaSettings ml;
  ml.local_search.step_ratio = 0.0;
  EXPECT_NE(message([&] { mlia(ev, ml, RunControl{}); }).find("step_ratio"), std::string::npos);
  RunControl rc;
  rc.max_generations = 0;
  EXPECT_NE(message([&] { spea2(ev, Spea2Settings{}, rc); }).find("max_generations"), std::string::npos);
  rc = RunControl{};
  rc.decision_step = {1.0, 1.0};
  EXPECT_NE(message([&] { nsga2(ev, Nsga2Settings{}, rc); }).find("decision_step"), std::string::npos);
}

TEST(MooBudget, BudgetCutsTheLastBatchExactlyForEveryAlgorithm) {
  const FunctionProblem p = two_spheres_problem();
  BatchEvaluator ev(p, 1);
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm, MooAlgorithm::mlia_nlopt_praxis}) {
    const std::uint64_t start = ev.evaluation_count();
    const MooResult r = run(a, ev, budget(777), 40);
    EXPECT_EQ(r.evaluations, 777U) << r.algorithm;
    EXPECT_EQ(ev.evaluation_count() - start, 777U) << r.algorithm;
    EXPECT_EQ(r.stop_reason, "evaluation budget");
    EXPECT_EQ(r.history.back().evaluations, 777U);
  }
}

// A simulation budget counts distinct points on the decision grid, what a cached expensive
// problem really runs: the cache in front of the problem counts them independently. On a
// coarse grid repeats are common, so the run evaluates more points than it simulates.
TEST(MooBudget, SimulationBudgetStopsAtExactlyThatManyDistinctPointsForEveryAlgorithm) {
  const FunctionProblem p = two_spheres_problem();
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
                         MooAlgorithm::mlia_gp_hm, MooAlgorithm::mlia_nlopt_praxis}) {
    EvaluationCache cache;
    const CachedProblem cached(p, cache);
    BatchEvaluator ev(cached, 1);
    RunControl rc;
    rc.max_generations = 0;
    rc.max_simulations = 300;
    rc.decision_step = {0.1};  // 11^3 points
    const MooResult r = run(a, ev, rc, 40);
    EXPECT_EQ(r.simulations, 300U) << r.algorithm;
    EXPECT_EQ(cache.simulations(), 300U) << r.algorithm;
    EXPECT_EQ(r.evaluations, ev.evaluation_count()) << r.algorithm;
    EXPECT_GE(r.evaluations, r.simulations) << r.algorithm;
    EXPECT_EQ(r.stop_reason, "simulation budget") << r.algorithm;
  }
}

// A grid the population covers leaves NSGA-II and SPEA2 no new child (they never repeat a
// population's point): the run ends there instead of waiting for a budget that no longer grows.
TEST(MooBudget, ARunWhoseOffspringAreAllKnownPointsEnds) {
  const FunctionProblem p = two_spheres_problem();
  BatchEvaluator ev(p, 1);
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2}) {
    RunControl rc;
    rc.max_generations = 0;
    rc.max_evaluations = 1000000;
    rc.decision_step = {2.0};  // the unit box holds one grid point, (0, 0, 0)
    const MooResult r = run(a, ev, rc, 40);
    EXPECT_EQ(r.stop_reason, "no new points") << r.algorithm;
    EXPECT_EQ(r.simulations, 1U) << r.algorithm;
    EXPECT_EQ(r.evaluations, 40U) << r.algorithm;  // the initial population only
  }
}

TEST(MooBudget, NniaGenerationCostsBetweenNcAndNcPlusNaMinusOneEvaluations) {
  // The ceiling of eq. 5.8 makes |C| between nC and nC + nA - 1 (Table 5.1: 220 and 44).
  const BenchmarkProblem bp = make_benchmark("zdt1-3");
  BatchEvaluator ev(*bp.problem, 1);
  RunControl rc;
  rc.max_generations = 5;
  const MooResult r = run_moo(MooAlgorithm::nnia, ev, 220, MutationPreset::table_5_1, rc);
  ASSERT_EQ(r.history.size(), 6U);
  EXPECT_EQ(r.history[0].evaluations, 220U);  // the initial population
  for (std::size_t g = 1; g < r.history.size(); ++g) {
    const std::uint64_t cost = r.history[g].evaluations - r.history[g - 1].evaluations;
    EXPECT_GE(cost, 220U) << g;
    EXPECT_LE(cost, 220U + 44U - 1U) << g;
  }
  // MLIA pays the same plus its local search.
  const MooResult m = run_moo(MooAlgorithm::mlia_gp_hm, ev, 220, MutationPreset::table_5_1, rc);
  for (std::size_t g = 1; g < m.history.size(); ++g) {
    EXPECT_GT(m.history[g].evaluations - m.history[g - 1].evaluations, 220U + 44U) << g;
  }
}

TEST(MooFailures, FailedEvaluationsAreCountedAndNeverReachTheFront) {
  // A solver that fails (throws) in a corner of the box, as a SiL shift may: the batch
  // evaluator scores those points with the worst objectives, which no front keeps.
  const FunctionProblem p("failing corner", {{0, 0, 0}, {1, 1, 1}}, 2, [](const Vector& x) -> Vector {
    if (x[0] > 0.7 && x[1] > 0.7) throw std::runtime_error("simulated CVODE failure");
    return two_spheres(x);
  });
  BatchEvaluator ev(p, 2);
  RunControl rc;
  rc.max_generations = 10;
  for (MooAlgorithm a : {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_gp_hm}) {
    const std::size_t logged = ev.failures().size();
    const MooResult r = run(a, ev, rc, 40);
    EXPECT_GT(r.failures, 0U) << r.algorithm;
    EXPECT_EQ(r.failures, ev.failures().size() - logged) << r.algorithm;
    for (const Individual& ind : r.front) {
      EXPECT_LT(ind.f[0], 1e6) << r.algorithm;
      EXPECT_FALSE(ind.x[0] > 0.7 && ind.x[1] > 0.7) << r.algorithm;
    }
  }
}
