// GA operators of thesis §3.3.1: fitness eq. 3.21, rank roulette eq. 3.22 / Table 3.1,
// one-point crossover, random mutation, truncation survival.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "amtcal/calib/opt/ga_operators.hpp"
#include "amtcal/calib/opt/random.hpp"

using namespace amtcal::calib::opt;

namespace {

Chromosome random_chromosome(Random& rng, std::size_t length) {
  Chromosome c(length);
  for (std::uint8_t& b : c) b = rng.bernoulli(0.5) ? 1 : 0;
  return c;
}

std::size_t hamming(const Chromosome& a, const Chromosome& b) {
  std::size_t d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] != b[i]) ? 1 : 0;
  return d;
}

/// |k - N p| <= 5 sigma of the binomial distribution.
void expect_binomial(std::size_t k, std::size_t n, double p, const std::string& what) {
  const double mean = static_cast<double>(n) * p;
  const double sigma = std::sqrt(static_cast<double>(n) * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(k), mean, 5.0 * sigma) << what;
}

}  // namespace

TEST(GaFitness, IsOneOverOnePlusTheObjective) {
  EXPECT_EQ(fitness_from_objective(0.0), 1.0);
  EXPECT_DOUBLE_EQ(fitness_from_objective(0.006), 1.0 / 1.006);  // e_NRMS 0.6 % (Table 3.7's GA result)
  EXPECT_GT(fitness_from_objective(0.01), fitness_from_objective(0.02));
  EXPECT_THROW(fitness_from_objective(-0.1), std::domain_error);
  EXPECT_THROW(fitness_from_objective(std::nan("")), std::domain_error);
}

TEST(GaRankRoulette, ReproducesTable31ForSelectivePressure11) {
  // Table 3.1 (n = 11, SP = 1.1): fitness [%], scaled rank, probability, cumulative probability,
  // rows from the fittest (Pos 11) to the least fit (Pos 1).
  const double fitness_pct[11] = {95, 30, 20, 15, 10, 9, 8, 7, 4, 3, 1};
  const double rank[11] = {1.10, 1.08, 1.06, 1.04, 1.02, 1.00, 0.98, 0.96, 0.94, 0.92, 0.90};
  const double probability[11] = {0.1000, 0.0982, 0.0964, 0.0945, 0.0927, 0.0909,
                                  0.0891, 0.0873, 0.0855, 0.0836, 0.0818};
  const double cumulative[11] = {0.1000, 0.1982, 0.2946, 0.3891, 0.4818, 0.5727,
                                 0.6618, 0.7491, 0.8346, 0.9182, 1.0000};
  for (std::size_t k = 0; k < 11; ++k) EXPECT_NEAR(scaled_rank(11 - k, 11, 1.1), rank[k], 1e-12) << k;

  // The population in a shuffled order: the wheel must sort it by fitness itself.
  const std::size_t shuffled[11] = {4, 9, 0, 7, 2, 10, 5, 1, 8, 3, 6};  // population slot -> table row
  std::vector<double> population(11);
  for (std::size_t slot = 0; slot < 11; ++slot) population[slot] = fitness_pct[shuffled[slot]] / 100.0;
  const RouletteWheel w = make_rank_roulette(population, 1.1);
  for (std::size_t k = 0; k < 11; ++k) {
    EXPECT_EQ(population[w.order[k]], fitness_pct[k] / 100.0) << k;
    EXPECT_NEAR(w.probability[k], probability[k], 0.5e-4) << k;  // the table rounds to 4 decimals
    // The table accumulates its rounded probabilities, so its column drifts by up to 1e-4.
    EXPECT_NEAR(w.cumulative[k], cumulative[k], 1e-4) << k;
  }
  // Fig. 3.16: the random number 0.2012 lies between 0.1982 and 0.2946 -> the 20 % individual.
  EXPECT_EQ(population[w.pick(0.2012)], 0.20);
  EXPECT_EQ(population[w.pick(0.0)], 0.95);
  EXPECT_EQ(population[w.pick(0.9999999)], 0.01);
}

TEST(GaRankRoulette, SelectivePressureSetsTheBestAndWorstSamplingRates) {
  // §3.3.1: the expected sampling rate of the best is SP, of the worst 2 - SP (probability x n).
  const std::vector<double> f = {0.3, 0.9, 0.5, 0.1, 0.7};
  for (double sp : {1.0, 1.5, 2.0}) {
    const RouletteWheel w = make_rank_roulette(f, sp);
    EXPECT_NEAR(w.probability.front() * 5.0, sp, 1e-12);
    EXPECT_NEAR(w.probability.back() * 5.0, 2.0 - sp, 1e-12);
    EXPECT_EQ(w.cumulative.back(), 1.0);
  }
}

TEST(GaRankRoulette, SpinsSampleEachIndividualWithItsProbability) {
  const std::vector<double> f = {0.3, 0.9, 0.5, 0.1, 0.7};
  const RouletteWheel w = make_rank_roulette(f, 1.8);
  Random rng(11);
  const std::size_t spins = 40000;
  std::vector<std::size_t> hits(f.size(), 0);
  for (std::size_t i = 0; i < spins; ++i) ++hits[w.pick(rng.uniform())];
  for (std::size_t k = 0; k < f.size(); ++k) {
    expect_binomial(hits[w.order[k]], spins, w.probability[k], "position " + std::to_string(k));
  }
}

TEST(GaCrossover, OnePointCrossoverPreservesTheBitsAtEveryLocus) {
  Random rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t length = 2 + static_cast<std::size_t>(rng.below(60));
    const Chromosome a = random_chromosome(rng, length), b = random_chromosome(rng, length);
    for (std::size_t cut = 1; cut < length; ++cut) {
      Chromosome c1, c2;
      one_point_crossover(a, b, cut, c1, c2);
      ASSERT_EQ(c1.size(), length);
      ASSERT_EQ(c2.size(), length);
      for (std::size_t i = 0; i < length; ++i) {
        // the two children carry the parents' two bits at each locus, ...
        EXPECT_EQ(std::minmax(c1[i], c2[i]), std::minmax(a[i], b[i])) << i;
        // ... child 1 from a before the cut and from b after it.
        EXPECT_EQ(c1[i], i < cut ? a[i] : b[i]) << i;
      }
    }
  }
  Chromosome c1, c2;
  EXPECT_THROW(one_point_crossover(Chromosome(4, 0), Chromosome(4, 1), 0, c1, c2), std::invalid_argument);
  EXPECT_THROW(one_point_crossover(Chromosome(4, 0), Chromosome(4, 1), 4, c1, c2), std::invalid_argument);
  EXPECT_THROW(one_point_crossover(Chromosome(4, 0), Chromosome(5, 1), 2, c1, c2), std::invalid_argument);
}

TEST(GaMutation, InvertsExactlyTheRequestedNumberOfUniformlyChosenBits) {
  Random rng(5);
  const std::size_t length = 10, bits = 3, trials = 20000;
  std::vector<std::size_t> flips(length, 0);
  for (std::size_t t = 0; t < trials; ++t) {
    const Chromosome before = random_chromosome(rng, length);
    Chromosome after = before;
    mutate_bits(after, bits, rng);
    ASSERT_EQ(hamming(before, after), bits);
    for (std::size_t i = 0; i < length; ++i) flips[i] += (before[i] != after[i]) ? 1 : 0;
  }
  // Each locus is among the 3 of 10 with probability 0.3.
  for (std::size_t i = 0; i < length; ++i) expect_binomial(flips[i], trials, 0.3, "locus " + std::to_string(i));
  Chromosome c(4, 0);
  mutate_bits(c, 4, rng);
  EXPECT_EQ(c, Chromosome(4, 1));
  EXPECT_THROW(mutate_bits(c, 5, rng), std::invalid_argument);
}

TEST(GaTruncation, KeepsTheFittestFittestFirstAndTiesKeepTheIncumbent) {
  const std::vector<double> f = {0.5, 0.9, 0.2, 0.9, 0.7, 0.1, 0.8};
  const std::vector<std::size_t> keep = truncation_survivors(f, 4);
  EXPECT_EQ(keep, (std::vector<std::size_t>{1, 3, 6, 4}));
  // Independently: the kept are the 4 largest values.
  std::vector<double> sorted = f;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  for (std::size_t k = 0; k < keep.size(); ++k) EXPECT_EQ(f[keep[k]], sorted[k]);
  EXPECT_EQ(truncation_survivors(f, 10).size(), f.size());
}

TEST(GaOffspring, EachOffspringIsMutatedWithTheMutationProbability) {
  // All parents all-zero: crossover cannot create ones, so an offspring with ones was mutated,
  // and then it has exactly bits_per_mutation of them.
  const std::vector<Chromosome> parents(4, Chromosome(20, 0));
  const std::vector<double> fitness = {0.4, 0.3, 0.2, 0.1};
  for (double p : {0.5, 0.2}) {
    GaSettings s;
    s.mutation_probability = p;
    s.bits_per_mutation = 2;
    Random rng(17);
    const std::size_t count = 10001;
    const std::vector<Chromosome> children = make_offspring(parents, fitness, s, count, rng);
    ASSERT_EQ(children.size(), count);
    std::size_t mutated = 0;
    for (const Chromosome& c : children) {
      const auto ones = static_cast<std::size_t>(std::count(c.begin(), c.end(), 1));
      ASSERT_TRUE(ones == 0 || ones == 2) << ones;
      mutated += (ones > 0) ? 1 : 0;
    }
    expect_binomial(mutated, count, p, "mutation probability " + std::to_string(p));
  }
}

TEST(GaOffspring, PairsAreRecombinedWithTheCrossoverProbability) {
  // Parents all-zero and all-one, SP = 1 (uniform picks), no mutation: the first child of a
  // pair mixes zeros and ones iff the two picks differ (probability 1/2) and the pair crossed.
  const std::vector<Chromosome> parents = {Chromosome(16, 0), Chromosome(16, 1)};
  GaSettings s;
  s.selective_pressure = 1.0;
  s.mutation_probability = 0.0;
  Random rng(23);
  const std::size_t pairs = 10000;
  const std::vector<Chromosome> children = make_offspring(parents, {0.6, 0.5}, s, 2 * pairs, rng);
  std::size_t mixed = 0;
  for (std::size_t k = 0; k < pairs; ++k) {
    const Chromosome& c = children[2 * k];
    const auto ones = std::count(c.begin(), c.end(), 1);
    mixed += (ones > 0 && ones < 16) ? 1 : 0;
  }
  expect_binomial(mixed, pairs, 0.5 * s.crossover_probability, "crossover");
}

TEST(GaTruncation, DistinctSurvivorsKeepEachChromosomeOnceWhileThereAreEnough) {
  const Chromosome a = {0, 0}, b = {0, 1}, c = {1, 0}, d = {1, 1};
  //                                   0    1    2    3    4    5
  const std::vector<Chromosome> chromosomes = {a, a, b, a, c, d};
  const std::vector<double> fitness = {0.9, 0.9, 0.8, 0.9, 0.5, 0.4};
  EXPECT_EQ(distinct_truncation_survivors(fitness, chromosomes, 3), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(distinct_truncation_survivors(fitness, chromosomes, 4), (std::vector<std::size_t>{0, 2, 4, 5}));
  // Only 4 distinct: the fittest duplicate fills the fifth place, in fitness order.
  EXPECT_EQ(distinct_truncation_survivors(fitness, chromosomes, 5), (std::vector<std::size_t>{0, 1, 2, 4, 5}));
  // The plain truncation keeps the copies.
  EXPECT_EQ(truncation_survivors(fitness, 3), (std::vector<std::size_t>{0, 1, 3}));
}
