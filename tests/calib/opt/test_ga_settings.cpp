// GA settings: Table 3.2 defaults and the rejection of bad values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "amtcal/calib/opt/ga.hpp"

using namespace amtcal::calib::opt;

namespace {

std::string only_error(const GaSettings& s, std::size_t chromosome_bits = 0) {
  const std::vector<SettingError> e = validate(s, chromosome_bits);
  if (e.size() != 1) return std::to_string(e.size()) + " errors";
  return e.front().message();
}

Vector sum_of_squares(const Vector& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return {s};
}

}  // namespace

TEST(GaSettings, DefaultsAreTable32AndValid) {
  const GaSettings s;
  EXPECT_EQ(s.population_size, 60U);
  EXPECT_EQ(s.max_generations, 30U);
  EXPECT_EQ(s.crossover_probability, 0.95);
  EXPECT_EQ(s.mutation_probability, 0.5);
  EXPECT_EQ(s.offspring_fraction, 0.5);
  EXPECT_TRUE(validate(s, 49).empty());
  EXPECT_EQ(offspring_count(s), 30U);  // 50 % of the parent population
}

TEST(GaSettings, OffspringCountRoundsAndIsAtLeastOne) {
  GaSettings s;
  s.population_size = 3;
  EXPECT_EQ(offspring_count(s), 2U);  // round(1.5)
  s.population_size = 2;
  s.offspring_fraction = 0.1;
  EXPECT_EQ(offspring_count(s), 1U);
}

TEST(GaSettings, EachBadSettingIsRejectedNamingTheSettingAndTheAllowedRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  GaSettings s;
  s.population_size = 1;
  EXPECT_EQ(only_error(s), "population_size: 1 is out of range (allowed 2 .. 100000)");
  s = GaSettings{};
  s.max_generations = 0;
  EXPECT_EQ(only_error(s), "max_generations: 0 is out of range (allowed 1 .. 100000)");
  s = GaSettings{};
  s.crossover_probability = 1.5;
  EXPECT_EQ(only_error(s), "crossover_probability: 1.5 is out of range (allowed [0, 1])");
  s.crossover_probability = nan;
  EXPECT_EQ(only_error(s), "crossover_probability: nan is out of range (allowed [0, 1])");
  s = GaSettings{};
  s.mutation_probability = -0.1;
  EXPECT_EQ(only_error(s), "mutation_probability: -0.1 is out of range (allowed [0, 1])");
  s = GaSettings{};
  s.bits_per_mutation = 0;
  EXPECT_EQ(only_error(s), "bits_per_mutation: 0 is out of range (allowed 1 .. the chromosome length)");
  s.bits_per_mutation = 50;
  EXPECT_EQ(only_error(s, 49), "bits_per_mutation: 50 is out of range (allowed 1 .. 49, the chromosome length)");
  s = GaSettings{};
  s.offspring_fraction = 0.0;
  EXPECT_EQ(only_error(s), "offspring_fraction: 0 is out of range (allowed (0, 1])");
  s = GaSettings{};
  s.selective_pressure = 2.5;
  EXPECT_EQ(only_error(s), "selective_pressure: 2.5 is out of range (allowed [1, 2])");
  s.selective_pressure = 0.99;
  EXPECT_EQ(only_error(s), "selective_pressure: 0.99 is out of range (allowed [1, 2])");
  s.selective_pressure = inf;
  EXPECT_EQ(only_error(s), "selective_pressure: inf is out of range (allowed [1, 2])");
  // Several at once: all reported.
  s.population_size = 0;
  s.mutation_probability = 2.0;
  EXPECT_EQ(validate(s).size(), 3U);
}

TEST(GaSettings, RunRejectsBadSettingsAndInconsistentProblemsBeforeEvaluating) {
  const FunctionProblem sphere("sphere", {{-1.0, -1.0}, {1.0, 1.0}}, 1, sum_of_squares);
  BatchEvaluator be(sphere, 1);
  const GeneLayout layout({Gene::real("x", -1.0, 1.0, 0.01), Gene::real("y", -1.0, 1.0, 0.01)});
  auto message_of = [&](const GeneLayout& l, const GaSettings& s) {
    try {
      run_ga(be, l, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  GaSettings bad;
  bad.selective_pressure = 3.0;
  bad.population_size = 1;
  EXPECT_EQ(message_of(layout, bad),
            "population_size: 1 is out of range (allowed 2 .. 100000)\n"
            "selective_pressure: 3 is out of range (allowed [1, 2])");
  GaSettings too_many_bits;
  too_many_bits.bits_per_mutation = 17;  // the chromosome has 2 x 8 bits
  EXPECT_NE(message_of(layout, too_many_bits).find("bits_per_mutation: 17 is out of range (allowed 1 .. 16"),
            std::string::npos);
  const GaSettings ok;
  EXPECT_NE(message_of(GeneLayout({Gene::real("x", -1.0, 1.0, 0.01)}), ok).find("1 genes, problem 'sphere' 2"),
            std::string::npos);
  EXPECT_NE(message_of(GeneLayout({Gene::real("x", -1.0, 1.0, 0.01), Gene::real("y", -2.0, 1.0, 0.01)}), ok)
                .find("gene y range [-2, 1] is outside the problem's bounds [-1, 1]"),
            std::string::npos);
  EXPECT_THROW(run_ga(be, layout, ok, {}, std::vector<Vector>(61, Vector{0.0, 0.0})), std::invalid_argument);
  EXPECT_THROW(run_ga(be, layout, ok, {}, {Vector{0.0}}), std::invalid_argument);  // wrong dimension
  EXPECT_EQ(be.evaluation_count(), 0U);

  const FunctionProblem two("two", {{-1.0}, {1.0}}, 2, [](const Vector& x) { return Vector{x[0], -x[0]}; });
  BatchEvaluator be2(two, 1);
  EXPECT_THROW(run_ga(be2, GeneLayout({Gene::real("x", -1.0, 1.0, 0.01)}), ok), std::invalid_argument);
}
