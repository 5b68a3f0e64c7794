// SBX, polynomial mutation, one-point recombination and GP-HM (eq. 5.11-5.15).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "amtcal/calib/opt/gp_hm_mutation.hpp"
#include "amtcal/calib/opt/one_point_crossover.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"
#include "amtcal/calib/opt/sbx_crossover.hpp"
#include "amtcal/calib/opt/sbx_offspring.hpp"

using namespace amtcal::calib::opt;

namespace {
// The shift problem's box: t1, t2, t3 in [75, 250] ms.
const Bounds kShiftBox{{75.0, 75.0, 75.0}, {250.0, 250.0, 250.0}};

bool inside(const Vector& x, const Bounds& b) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!(x[j] >= b.lower[j] && x[j] <= b.upper[j])) return false;
  }
  return true;
}
}  // namespace

TEST(Sbx, ChildrenStayInBoundsAndEqualParentValuesAreInherited) {
  Random rng(11);
  const SbxSettings s{1.0, 20.0};
  int crossed = 0;
  for (int t = 0; t < 2000; ++t) {
    const Vector p1{rng.uniform(75, 250), 75.0, 120.0};
    const Vector p2{rng.uniform(75, 250), 250.0, 120.0};
    const auto [c1, c2] = sbx_crossover(p1, p2, kShiftBox, s, rng);
    ASSERT_TRUE(inside(c1, kShiftBox));
    ASSERT_TRUE(inside(c2, kShiftBox));
    EXPECT_EQ(c1[2], 120.0);  // nothing to recombine where the parents agree
    EXPECT_EQ(c2[2], 120.0);
    crossed += c1[0] != p1[0] && c1[0] != p2[0] ? 1 : 0;
  }
  // Each variable is crossed with probability 0.5 (Deb's code).
  EXPECT_NEAR(crossed, 1000, 120);
  // Probability 0: copies.
  const auto [a, b] = sbx_crossover({80, 90, 100}, {200, 210, 220}, kShiftBox, {0.0, 20.0}, rng);
  EXPECT_EQ(a, (Vector{80, 90, 100}));
  EXPECT_EQ(b, (Vector{200, 210, 220}));
}

TEST(PolynomialMutation, StaysInBoundsAndMutatesAtTheRate) {
  Random rng(5);
  std::size_t changed = 0;
  const int trials = 20000;
  for (int t = 0; t < trials; ++t) {
    Vector x{75.0, 162.5, 250.0};
    changed += polynomial_mutation(x, kShiftBox, {0.0, 20.0}, rng);  // rate 1/n = 1/3
    ASSERT_TRUE(inside(x, kShiftBox));
  }
  const double share = static_cast<double>(changed) / (3.0 * trials);
  EXPECT_NEAR(share, 1.0 / 3.0, 5.0 * std::sqrt((1.0 / 3.0) * (2.0 / 3.0) / (3.0 * trials)));
}

TEST(OnePointCrossover, ChildIsAHeadOfOneParentAndATailOfTheOther) {
  Random rng(2);
  int cut_seen[3] = {0, 0, 0};
  for (int t = 0; t < 3000; ++t) {
    const Vector c = one_point_crossover({1, 2, 3, 4}, {10, 20, 30, 40}, rng);
    std::size_t cut = 0;
    while (cut < 4 && c[cut] < 10) ++cut;
    ASSERT_GE(cut, 1U);
    ASSERT_LE(cut, 3U);
    for (std::size_t j = cut; j < 4; ++j) ASSERT_EQ(c[j], 10.0 * static_cast<double>(j + 1));
    ++cut_seen[cut - 1];
  }
  for (int n : cut_seen) EXPECT_NEAR(n, 1000, 150);  // cut uniform in 1..3
  EXPECT_EQ(one_point_crossover({5}, {7}, rng), Vector{5});
}

TEST(GpHm, MutationProbabilityFollowsEq515) {
  const double minpm = 1.0 / 3.0;
  const double p = 0.2;
  // (1 + p) minpm - 2 p minpm G/Gmax up to half the run, then minpm.
  EXPECT_NEAR(gp_hm_mutation_probability(0.0, minpm, p), 0.4, 1e-15);
  EXPECT_NEAR(gp_hm_mutation_probability(0.25, minpm, p), 0.4 - 2.0 * 0.2 / 3.0 * 0.25, 1e-15);
  EXPECT_NEAR(gp_hm_mutation_probability(11.0 / 22.0, minpm, p), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(gp_hm_mutation_probability(12.0 / 22.0, minpm, p), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(gp_hm_mutation_probability(1.0, minpm, p), 1.0 / 3.0, 1e-15);

  // The share of mutated variables follows it (polynomial mode, asp 0).
  Random rng(9);
  const GpHmSettings s;
  for (double progress : {0.0, 0.25, 0.9}) {
    const double pm = gp_hm_mutation_probability(progress, minpm, p);
    std::size_t changed = 0;
    const int trials = 20000;
    for (int t = 0; t < trials; ++t) {
      Vector x{100.0, 162.5, 200.0};
      const Vector before = x;
      gp_hm_mutate(x, kShiftBox, 0.0, pm, s, rng);
      for (std::size_t j = 0; j < 3; ++j) changed += x[j] != before[j] ? 1 : 0;
    }
    const double n = 3.0 * trials;
    EXPECT_NEAR(static_cast<double>(changed) / n, pm, 5.0 * std::sqrt(pm * (1 - pm) / n)) << progress;
  }
}

TEST(GpHm, SwitchFollowsEq514AndGaussianShareMatchesIt) {
  // asp = (xm - ym G/Gmax)(fit - min)/(max - min): G/Gmax 0.5, fit 0.6 in [0.2, 1.0] -> 0.2 * 0.5.
  EXPECT_NEAR(gp_hm_switch(0.5, 0.6, 0.2, 1.0, 0.3, 0.2), 0.1, 1e-15);
  EXPECT_NEAR(gp_hm_switch(0.0, 1.0, 0.2, 1.0, 0.3, 0.2), 0.3, 1e-15);  // least crowded, start
  EXPECT_NEAR(gp_hm_switch(1.0, 1.0, 0.2, 1.0, 0.3, 0.2), 0.1, 1e-15);  // least crowded, end
  EXPECT_EQ(gp_hm_switch(0.3, 0.2, 0.2, 1.0, 0.3, 0.2), 0.0);           // most crowded: never Gaussian
  EXPECT_NEAR(gp_hm_switch(0.0, 0.5, 0.5, 0.5, 0.3, 0.2), 0.3, 1e-15);  // equal fitness: factor 1

  // Empirical share of Gaussian mutations over antibodies with fitness spread in [0, 1].
  Random rng(4);
  const GpHmSettings s;
  for (double progress : {0.0, 0.5, 1.0}) {
    double expected = 0.0;
    std::size_t gaussian = 0;
    const int trials = 44000;  // a multiple of the 11 fitness levels
    for (int t = 0; t < trials; ++t) {
      const double fit = static_cast<double>(t % 11) / 10.0;
      const double asp = gp_hm_switch(progress, fit, 0.0, 1.0, s.xm, s.ym);
      expected += asp;
      Vector x{100.0, 162.5, 200.0};
      if (gp_hm_mutate(x, kShiftBox, asp, 0.4, s, rng) == MutationMode::gaussian) ++gaussian;
    }
    expected /= trials;  // mean asp: (0.3 - 0.2 progress) * 0.5
    EXPECT_NEAR(expected, (0.3 - 0.2 * progress) * 0.5, 1e-12);
    EXPECT_NEAR(static_cast<double>(gaussian) / trials, expected, 5.0 * std::sqrt(expected * (1 - expected) / trials))
        << progress;
  }
}

TEST(GpHm, OffspringStayInBoundsAndGaussianStepHasTheStatedSpread) {
  Random rng(8);
  const GpHmSettings s;
  double sum2 = 0.0;
  int n = 0;
  for (int t = 0; t < 20000; ++t) {
    const bool gaussian = t % 2 == 0;
    Vector x{75.0, 162.5, 250.0};  // at both bounds and the centre
    gp_hm_mutate(x, kShiftBox, gaussian ? 1.0 : 0.0, 1.0, s, rng);
    ASSERT_TRUE(inside(x, kShiftBox));
    if (gaussian) {
      const double delta = (x[1] - 162.5) / 175.0;  // eq. 5.11: δ = (c' - c)/(yu - yd)
      sum2 += delta * delta;
      ++n;
    }
  }
  // δ = 0.1 N(0,1) (eq. 5.13); from the centre, clipping (|δ| > 0.5, 5σ) is negligible.
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1, 0.003);
}

TEST(GpHm, PolynomialDeltaUsesTheLargerRoomInBothBranches) {
  // Eq. 5.12 as printed: room = max(yu - c, c - yd)/(yu - yd). At the centre room = 0.5 and
  // r -> 0 gives δ -> 0.5^... : (0 + 1 * 0.5^21)^(1/21) - 1 = -0.5.
  EXPECT_NEAR(gp_hm_polynomial_delta(0.0, 162.5, 75, 250, 20), -0.5, 1e-12);
  EXPECT_NEAR(gp_hm_polynomial_delta(0.5, 162.5, 75, 250, 20), 0.0, 1e-12);
  // r = 0.25: (0.5 + 0.5 * 0.5^21)^(1/21) - 1.
  EXPECT_NEAR(gp_hm_polynomial_delta(0.25, 162.5, 75, 250, 20),
              std::pow(0.5 + 0.5 * std::pow(0.5, 21), 1.0 / 21.0) - 1.0, 1e-15);
  // Consequence of the printed form: a variable on a bound has room 1 and δ = 0.
  EXPECT_NEAR(gp_hm_polynomial_delta(0.1, 75, 75, 250, 20), 0.0, 1e-15);
  EXPECT_NEAR(gp_hm_polynomial_delta(0.9, 250, 75, 250, 20), 0.0, 1e-15);
}

TEST(GpHm, SettingsValidationNamesTheSetting) {
  GpHmSettings s;
  s.ym = 0.5;  // above xm
  try {
    s.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ym"), std::string::npos);
  }
}

// The offspring step never returns a point already in the pool or twice, as the decision grid
// maps it; with crossover and mutation off every draw copies a parent, so nothing is new.
TEST(SbxOffspring, ChildrenAreNewPointsOnTheGridOrThereAreFewer) {
  Random rng(3);
  const auto whole_ms = [](Vector x) {
    for (double& v : x) v = std::round(v);
    return x;
  };
  std::vector<Individual> pool;
  for (int i = 0; i < 20; ++i) pool.push_back({whole_ms({rng.uniform(75, 250), rng.uniform(75, 250), 120.0}), {}});
  std::size_t parent = 0;
  const auto next_parent = [&] { return parent++ % pool.size(); };
  const std::vector<Vector> children =
      sbx_offspring(pool, 40, next_parent, {0.9, 20.0}, {0.0, 20.0}, kShiftBox, whole_ms, rng);
  EXPECT_EQ(children.size(), 40U);
  std::set<Vector> seen;
  for (const Individual& p : pool) seen.insert(p.x);
  for (const Vector& c : children) {
    EXPECT_TRUE(inside(c, kShiftBox));
    EXPECT_EQ(c, whole_ms(c));
    EXPECT_TRUE(seen.insert(c).second) << "a child repeats a parent or an earlier child";
  }
  const std::vector<Vector> copies =
      sbx_offspring(pool, 40, next_parent, {0.0, 20.0}, {1e-9, 20.0}, kShiftBox, whole_ms, rng);
  EXPECT_TRUE(copies.empty());
}
