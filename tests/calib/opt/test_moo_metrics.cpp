// Hypervolume, IGD and the convergence metric on sets computed by hand, and the benchmark
// problems against their analytic fronts.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/front_distance_metrics.hpp"
#include "amtcal/calib/opt/hypervolume.hpp"
#include "amtcal/calib/opt/moo_comparison.hpp"
#include "amtcal/calib/opt/random.hpp"

using namespace amtcal::calib::opt;

TEST(Hypervolume, TwoDimensionalStaircaseByHand) {
  // Reference (4,4); points (1,3), (2,2), (3,1): strips [1,2]x[3,4] = 1, [2,3]x[2,4] = 2,
  // [3,4]x[1,4] = 3 -> 6. A dominated point (3,3) and one outside the box (5,0) add nothing.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}}, {4, 4}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{3, 1}, {3, 3}, {1, 3}, {5, 0}, {2, 2}}, {4, 4}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0}}, {2, 3}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({}, {1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume({{1, 0.5}}, {1, 1}), 0.0);  // on the reference's boundary: no volume
}

TEST(Hypervolume, ThreeDimensionalSetByInclusionExclusion) {
  // Reference (1,1,1). Boxes of a = (0,0.5,0.5): 1*0.5*0.5 = 0.25; b = (0.5,0,0.5): 0.25;
  // c = (0.5,0.5,0): 0.25. Pairwise intersections (componentwise max): a∧b = (0.5,0.5,0.5)
  // -> 0.125, likewise a∧c, b∧c; triple (0.5,0.5,0.5) -> 0.125.
  // Union = 3*0.25 - 3*0.125 + 0.125 = 0.5.
  const std::vector<Vector> s{{0, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0}};
  EXPECT_NEAR(hypervolume(s, {1, 1, 1}), 0.5, 1e-15);
  // Adding the dominated (0.6, 0.6, 0.6) changes nothing.
  EXPECT_NEAR(hypervolume({{0, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0}, {0.6, 0.6, 0.6}}, {1, 1, 1}), 0.5, 1e-15);
  EXPECT_NEAR(hypervolume({{0.25, 0.25, 0.25}}, {1, 1, 1}), 0.421875, 1e-15);  // 0.75^3
}

TEST(Hypervolume, ThreeDimensionalRandomSetMatchesCellCounting) {
  // Points on a 1/8 grid; the dominated volume is a union of grid cells, counted one by one.
  Random rng(3);
  std::vector<Vector> pts;
  for (int i = 0; i < 12; ++i) {
    pts.push_back({static_cast<double>(rng.below(8)) / 8.0, static_cast<double>(rng.below(8)) / 8.0,
                   static_cast<double>(rng.below(8)) / 8.0});
  }
  int cells = 0;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 8; ++k) {
        const Vector lo{i / 8.0, j / 8.0, k / 8.0};  // the cell's lower corner
        for (const Vector& p : pts) {
          if (p[0] <= lo[0] && p[1] <= lo[1] && p[2] <= lo[2]) {
            ++cells;
            break;
          }
        }
      }
    }
  }
  EXPECT_NEAR(hypervolume(pts, {1, 1, 1}), cells / 512.0, 1e-12);
}

TEST(Igd, AnalyticFrontAgainstItselfIsZeroAndShiftedFrontByHand) {
  for (const std::string& name : benchmark_names()) {
    const BenchmarkProblem bp = make_benchmark(name);
    const std::vector<Vector> front = bp.sample_front(200);
    EXPECT_DOUBLE_EQ(igd(front, front), 0.0) << name;
  }
  // Every reference point's nearest obtained point is 0.1 away in f2.
  const std::vector<Vector> ref{{0, 1}, {0.5, 0.5}, {1, 0}};
  EXPECT_NEAR(igd({{0, 1.1}, {0.5, 0.6}, {1, 0.1}}, ref), 0.1, 1e-12);
}

TEST(ConvergenceMetric, NormalizedDistanceToReferenceSetByHand) {
  // P* spans f1 in [0, 2] and f2 in [0, 4] (eq. 5.17 normalizes by these ranges).
  const std::vector<Vector> p_star{{0, 4}, {1, 1}, {2, 0}};
  // (1, 2): nearest is (1, 1) at normalized distance 1/4. (2, 0) is in P*: 0. Mean 0.125.
  EXPECT_NEAR(convergence_metric({{1, 2}, {2, 0}}, p_star), 0.125, 1e-12);
  EXPECT_DOUBLE_EQ(convergence_metric(p_star, p_star), 0.0);
}

TEST(Benchmarks, StandardSizesAndParetoOptimalPointsLieOnTheAnalyticFront) {
  const BenchmarkProblem z1 = make_benchmark("zdt1");
  EXPECT_EQ(z1.problem->dimension(), 30U);
  EXPECT_EQ(make_benchmark("zdt2").problem->dimension(), 30U);
  EXPECT_EQ(make_benchmark("zdt3").problem->dimension(), 30U);
  const BenchmarkProblem z4 = make_benchmark("zdt4");
  EXPECT_EQ(z4.problem->dimension(), 10U);
  EXPECT_EQ(z4.problem->bounds().lower[1], -5.0);
  EXPECT_EQ(make_benchmark("zdt6").problem->dimension(), 10U);
  const BenchmarkProblem d2 = make_benchmark("dtlz2");
  EXPECT_EQ(d2.problem->dimension(), 12U);
  EXPECT_EQ(d2.problem->objective_count(), 3U);
  EXPECT_THROW(make_benchmark("zdt5"), std::invalid_argument);

  // g = 1 on the Pareto set: x2.. = 0 (ZDT1-4, 6), = 0.5 (DTLZ2).
  Vector x(30, 0.0);
  x[0] = 0.36;
  EXPECT_NEAR(zdt1(x)[1], 1.0 - 0.6, 1e-15);
  EXPECT_NEAR(zdt2(x)[1], 1.0 - 0.36 * 0.36, 1e-15);
  EXPECT_NEAR(zdt3(x)[1], 1.0 - 0.6 - 0.36 * std::sin(10.0 * M_PI * 0.36), 1e-15);
  Vector x10(10, 0.0);
  x10[0] = 0.36;
  EXPECT_NEAR(zdt4(x10)[1], 0.4, 1e-12);
  const double f1 = 1.0 - std::exp(-4.0 * 0.36) * std::pow(std::sin(6.0 * M_PI * 0.36), 6.0);
  EXPECT_NEAR(zdt6(x10)[0], f1, 1e-15);
  EXPECT_NEAR(zdt6(x10)[1], 1.0 - f1 * f1, 1e-15);
  Vector y(12, 0.5);
  y[0] = 0.3;
  y[1] = 0.7;
  const Vector f = dtlz2(y);
  EXPECT_NEAR(f[0] * f[0] + f[1] * f[1] + f[2] * f[2], 1.0, 1e-14);  // unit sphere
  // Off the Pareto set g > 1 pushes ZDT1 above its front.
  x[5] = 0.5;
  EXPECT_GT(zdt1(x)[1], 0.4);
}

TEST(Benchmarks, OptimalHypervolumesMatchDenseFrontSamples) {
  // Closed forms (ZDT1 1.21 - 1/3, ZDT2 1.21 - 2/3, ZDT6 via its f1 minimum, DTLZ2 1.331 - π/6)
  // against the exact hypervolume of dense samples of the analytic front (a sample
  // under-estimates by about half a strip per point).
  EXPECT_NEAR(make_benchmark("zdt1").optimal_hypervolume, 1.21 - 1.0 / 3.0, 1e-15);
  for (const char* name : {"zdt1", "zdt2", "zdt3", "zdt4", "zdt6"}) {
    const BenchmarkProblem bp = make_benchmark(name);
    const double sampled = hypervolume(bp.sample_front(4000), bp.reference_point);
    EXPECT_LT(sampled, bp.optimal_hypervolume + 1e-9) << name;
    EXPECT_NEAR(sampled, bp.optimal_hypervolume, 5e-4) << name;
  }
  const BenchmarkProblem d2 = make_benchmark("dtlz2");
  EXPECT_NEAR(d2.optimal_hypervolume, 1.331 - M_PI / 6.0, 1e-15);
  const double sampled = hypervolume(d2.sample_front(2000), d2.reference_point);
  EXPECT_LT(sampled, d2.optimal_hypervolume);
  EXPECT_NEAR(sampled, d2.optimal_hypervolume, 0.02);
}

TEST(ScoreRuns, ConvergenceAgainstAllRunsAndCoverageOfTheOthersByHand) {
  // Two algorithms, one seed. A = {(0,2), (2,0)}, B = {(1,1), (1.5,1.5)}:
  // P* = {(0,2), (1,1), (2,0)}, both objectives with range 2.
  MooResult a;
  a.algorithm = "A";
  a.evaluations = 10;
  a.front = {{{}, {0, 2}}, {{}, {2, 0}}};
  MooResult b;
  b.algorithm = "B";
  b.evaluations = 12;
  b.front = {{{}, {1, 1}}, {{}, {1.5, 1.5}}};
  const std::vector<ComparisonRow> rows =
      score_runs({{"p", 1, a, 0.5}, {"p", 1, b, 0.25}}, {3, 3}, {{0, 2}, {1, 1}, {2, 0}});
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0].algorithm, "A");
  EXPECT_EQ(rows[0].evaluations, 10U);
  EXPECT_DOUBLE_EQ(rows[0].hypervolume, 3 * 1 + 1 * 2);                   // strips [0,2]x[2,3] and [2,3]x[0,3]
  EXPECT_DOUBLE_EQ(rows[1].hypervolume, 2 * 2);                           // (1,1) alone; (1.5,1.5) is inside it
  EXPECT_DOUBLE_EQ(rows[0].convergence, 0.0);                             // both points are in P*
  EXPECT_NEAR(rows[1].convergence, (0.0 + std::sqrt(0.125)) / 2, 1e-12);  // (1.5,1.5): 0.25, 0.25 normalized
  EXPECT_DOUBLE_EQ(rows[0].coverage, 0.0);                                // A dominates neither (1,1) nor (1.5,1.5)
  EXPECT_DOUBLE_EQ(rows[1].coverage, 0.0);                                // B dominates neither of A's points
  EXPECT_NEAR(rows[0].igd, (0 + std::sqrt(2.0) + 0) / 3, 1e-12);
  EXPECT_DOUBLE_EQ(rows[1].wall_s, 0.25);
}
