// Non-dominated sorting, crowding distance, proportional cloning, Pareto archive, Chebyshev
// scalarization and the coverage metric on hand-made sets.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "amtcal/calib/opt/chebyshev.hpp"
#include "amtcal/calib/opt/coverage_metric.hpp"
#include "amtcal/calib/opt/crowding_distance.hpp"
#include "amtcal/calib/opt/immune_selection.hpp"
#include "amtcal/calib/opt/nondominated_sort.hpp"
#include "amtcal/calib/opt/pareto_archive.hpp"
#include "amtcal/calib/opt/proportional_cloning.hpp"

using namespace amtcal::calib::opt;

namespace {
// The five active antibodies of the worked example in thesis §5.1.3.
const std::vector<Vector> kWorkedExample{{1.0, 0.0}, {0.8, 0.1}, {0.6, 0.4}, {0.2, 0.7}, {0.0, 1.0}};
}  // namespace

TEST(Crowding, WorkedExampleOfSection513GivesThesisDistances) {
  const Vector d = crowding_distance(kWorkedExample);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(d[0], inf);
  EXPECT_EQ(d[4], inf);
  // (0.8, 0.1): neighbours 1.0/0.6 in f1 and 0.0/0.4 in f2, ranges 1: 0.4 + 0.4.
  EXPECT_NEAR(d[1], 0.8, 1e-12);
  EXPECT_NEAR(d[2], 1.2, 1e-12);                                // 0.6 + 0.6
  EXPECT_NEAR(d[3], 1.2, 1e-12);                                // 0.6 + 0.6
  const Vector fin = finite_crowding_distance(kWorkedExample);  // boundaries: 2 x 1.2
  const Vector expected{2.4, 0.8, 1.2, 1.2, 2.4};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(fin[i], expected[i], 1e-12) << i;
}

TEST(ProportionalCloning, WorkedExampleGivesSixTwoThreeThreeSix) {
  const std::vector<std::size_t> q = clone_counts(finite_crowding_distance(kWorkedExample), 20);
  EXPECT_EQ(q, (std::vector<std::size_t>{6, 2, 3, 3, 6}));
  // The clone population holds q_i copies of each, in order (eq. 5.7): 20 in all here.
  std::vector<Individual> active;
  for (const Vector& f : kWorkedExample) active.push_back({{f[0]}, f});
  std::vector<std::size_t> parent;
  const std::vector<Individual> clones = proportional_clones(active, 20, &parent);
  ASSERT_EQ(clones.size(), 20U);
  EXPECT_EQ(parent[0], 0U);
  EXPECT_EQ(parent[5], 0U);
  EXPECT_EQ(parent[6], 1U);
  EXPECT_EQ(parent[19], 4U);
  EXPECT_EQ(clones[7].f, kWorkedExample[1]);
}

TEST(ProportionalCloning, CeilingCanExceedNcAndEveryAntibodyGetsOne) {
  // Three equal shares of 10: ceil(3.33) = 4 each, 12 clones (> nc, §5.1.3).
  EXPECT_EQ(clone_counts({1.0, 1.0, 1.0}, 10), (std::vector<std::size_t>{4, 4, 4}));
  // A tiny share still gives one clone.
  EXPECT_EQ(clone_counts({1e-12, 1.0}, 10), (std::vector<std::size_t>{1, 10}));
}

TEST(Crowding, TwoPointsAreAllBoundariesAndFiniteFormMakesThemEqual) {
  const Vector fin = finite_crowding_distance({{0.0, 1.0}, {1.0, 0.0}});
  EXPECT_EQ(fin[0], fin[1]);
  EXPECT_TRUE(std::isfinite(fin[0]));
}

TEST(Crowding, LeastCrowdedSelectsLargestDistancesWithIndexTieBreak) {
  EXPECT_EQ(least_crowded({0.5, 2.0, 0.5, 3.0}, 3), (std::vector<std::size_t>{3, 1, 0}));
  EXPECT_EQ(least_crowded({1.0}, 5).size(), 1U);
}

TEST(NondominatedSort, HandMadeSetFallsIntoThreeFronts) {
  // 0 (1,4), 1 (2,2), 2 (4,1) non-dominated; 3 (3,3) dominated by 1; 4 (4,4) by 3; 5 = (2,2) duplicate of 1.
  const std::vector<Vector> f{{1, 4}, {2, 2}, {4, 1}, {3, 3}, {4, 4}, {2, 2}};
  const auto fronts = nondominated_fronts(f);
  ASSERT_EQ(fronts.size(), 3U);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{0, 1, 2, 5}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{3}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{4}));
  EXPECT_EQ(nondominated_indices(f), fronts[0]);
}

TEST(ParetoArchive, FilterDropsDominatedAndDuplicateObjectiveVectors) {
  const std::vector<Individual> pop{{{0}, {1, 4}}, {{1}, {2, 2}}, {{2}, {3, 3}}, {{3}, {2, 2}}, {{4}, {4, 1}}};
  const std::vector<Individual> nd = pareto_filter(pop);
  ASSERT_EQ(nd.size(), 3U);
  EXPECT_EQ(nd[1].x, Vector{1});  // the first of the two (2,2) is kept
  const std::vector<Individual> merged = pareto_merge(nd, {{{9}, {1.5, 1.5}}});
  ASSERT_EQ(merged.size(), 3U);  // (1.5,1.5) dominates (2,2)
  EXPECT_EQ(merged[2].x, Vector{9});
  const std::vector<Vector> p_star = combined_front({{{1, 4}, {3, 3}}, {{2, 2}, {3, 3}}});
  EXPECT_EQ(p_star, (std::vector<Vector>{{1, 4}, {2, 2}}));
}

TEST(ImmuneSelection, DominantPopulationIsCutByCrowdingKeepingBoundaries) {
  std::vector<Individual> b;
  for (const Vector& f : kWorkedExample) b.push_back({{f[0]}, f});
  b.push_back({{9}, {0.9, 0.9}});  // dominated by (0.8, 0.1)
  const std::vector<Individual> d = update_dominant(b, 3);
  ASSERT_EQ(d.size(), 3U);
  EXPECT_EQ(d[0].f, kWorkedExample[0]);  // infinite
  EXPECT_EQ(d[1].f, kWorkedExample[4]);  // infinite
  EXPECT_EQ(d[2].f, kWorkedExample[2]);  // 1.2, ahead of the equal (0.2, 0.7) by index
}

TEST(Chebyshev, WeightsEqualiseTheDeviationsAtTheClone) {
  const Vector z{0.0, 1.0};
  const Vector f{0.5, 3.0};  // deviations 0.5 and 2.0
  const Vector lambda = chebyshev_weights(f, z, 1e-12);
  EXPECT_NEAR(lambda[0] + lambda[1], 1.0, 1e-15);
  EXPECT_NEAR(lambda[0] / lambda[1], 4.0, 1e-12);
  EXPECT_NEAR(lambda[0] * 0.5, lambda[1] * 2.0, 1e-15);
  EXPECT_NEAR(chebyshev(f, lambda, z), 0.4, 1e-12);            // λ = (0.8, 0.2): 0.8 * 0.5
  EXPECT_NEAR(chebyshev({0.25, 3.0}, lambda, z), 0.4, 1e-12);  // better in f1 only: max unchanged
  EXPECT_NEAR(chebyshev({0.25, 2.0}, lambda, z), 0.2, 1e-12);  // dominating point: lower
}

TEST(CoverageMetric, HandMadeSets) {
  const std::vector<Vector> a{{1, 3}, {3, 1}};
  const std::vector<Vector> b{{2, 4}, {1, 3}, {0.5, 5}, {2, 2}};
  // (2,4) dominated by (1,3); (1,3) weakly (equal); (0.5,5) and (2,2) not: 2 of 4.
  EXPECT_DOUBLE_EQ(coverage(a, b), 0.5);
  EXPECT_DOUBLE_EQ(coverage(b, a), 0.5);  // (1,3) covered by itself, (3,1) by nothing
  EXPECT_DOUBLE_EQ(coverage(a, a), 1.0);
  EXPECT_DOUBLE_EQ(coverage(a, {}), 1.0);
  EXPECT_DOUBLE_EQ(coverage({}, a), 0.0);
}
