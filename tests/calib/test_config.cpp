// The config reader's promise: every bad value fails with file:line:column: field: reason.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_error.hpp"

using amtcal::calib::ConfigFile;
using amtcal::calib::InputError;

namespace {

// Reads a small "job" the way a real job does and returns the error text (or "ok").
std::string read_job(const std::string& text) {
  try {
    ConfigFile f = ConfigFile::parse(text, "job.toml");
    auto& root = f.root();
    auto ga = root.table("ga");
    (void)ga.integer("population", 2, 100000);
    (void)ga.number_or("crossover_probability", 0.95, {0.0, 1.0});
    const double lo = ga.number_or("lower", 0.0, {-1e6, 1e6});
    const double hi = ga.number_or("upper", 1.0, {-1e6, 1e6});
    if (lo > hi) ga.fail("lower", "lower bound above the upper bound " + std::to_string(hi));
    (void)ga.string_or("selection", "rank", {"rank", "tournament"});
    ga.finish();
    (void)root.string_or("name", "job");
    root.finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return "ok";
}

}  // namespace

TEST(Config, ValidJobReadsWithDefaults) {
  ConfigFile f = ConfigFile::parse("name = \"t\"\n[ga]\npopulation = 60\nupper = 2.5\n", "job.toml");
  auto ga = f.root().table("ga");
  EXPECT_EQ(ga.integer("population", 2, 1000), 60);
  EXPECT_EQ(ga.number_or("upper", 1.0, {0, 10}), 2.5);
  EXPECT_EQ(ga.number_or("lower", 0.25, {0, 10}), 0.25);
  EXPECT_EQ(ga.path(), "ga");
  EXPECT_EQ(read_job("name = \"t\"\n[ga]\npopulation = 60\nupper = 2.5\n"), "ok");
}

TEST(Config, IntegersAreAcceptedWhereNumbersAreExpected) {
  ConfigFile f = ConfigFile::parse("x = 3\ny = [1, 2.5]\n", "a.toml");
  EXPECT_EQ(f.root().number("x", {0, 10}), 3.0);
  EXPECT_EQ(f.root().numbers("y", {0, 10}, 1, 4), (std::vector<double>{1.0, 2.5}));
}

TEST(Config, EveryKindOfBadInputNamesFileLineColumnAndField) {
  EXPECT_EQ(read_job(""), "job.toml: empty file");
  EXPECT_EQ(read_job("[ga]\npopulaton = 60\n"), "job.toml:1: ga.population: required key missing");
  EXPECT_EQ(read_job("[ga]\npopulation = 60\npopulaton = 61\n"),
            "job.toml:3:1: ga.populaton: unknown key (known keys: crossover_probability, lower, population, "
            "selection, upper)");
  EXPECT_NE(read_job("[ga]\npopulation = 60\npopulation = 61\n").find("job.toml:3:"), std::string::npos);
  EXPECT_EQ(read_job("[ga]\npopulation = \"sixty\"\n"),
            "job.toml:2:14: ga.population: expected an integer, found a string (allowed 2 .. 100000)");
  EXPECT_EQ(read_job("[ga]\npopulation = 1\n"),
            "job.toml:2:14: ga.population: 1 is out of range (allowed 2 .. 100000)");
  EXPECT_EQ(read_job("[ga]\npopulation = 60\ncrossover_probability = nan\n"),
            "job.toml:3:25: ga.crossover_probability: must be a finite number, not nan or inf (allowed 0 .. 1)");
  EXPECT_EQ(read_job("[ga]\npopulation = 60\ncrossover_probability = inf\n"),
            "job.toml:3:25: ga.crossover_probability: must be a finite number, not nan or inf (allowed 0 .. 1)");
  EXPECT_EQ(read_job("[ga]\npopulation = 0x10\n"),
            "job.toml:2:14: ga.population: only decimal integers are accepted (allowed 2 .. 100000)");
  // TOML syntax errors: trailing junk in a number.
  EXPECT_NE(read_job("[ga]\npopulation = 60\ncrossover_probability = 1,5\n").find("job.toml:3:"), std::string::npos);
  EXPECT_NE(read_job("[ga]\npopulation = 12ms\n").find("job.toml:2:"), std::string::npos);
  EXPECT_EQ(read_job("[ga]\npopulation = 60\nlower = 5\nupper = 1\n"),
            "job.toml:3:9: ga.lower: lower bound above the upper bound 1.000000");
  EXPECT_EQ(read_job("[ga]\npopulation = 60\nselection = \"roulette\"\n"),
            "job.toml:3:13: ga.selection: 'roulette' is not one of: rank, tournament");
  EXPECT_EQ(read_job("ga = 3\n"), "job.toml:1:6: ga: expected a table, found an integer");
}

TEST(Config, MissingFileIsAnInputError) {
  try {
    (void)ConfigFile::load("/nonexistent/job.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/job.toml: cannot read: No such file or directory");
  }
}

TEST(Config, ArraysOfTablesAreReadEachWithItsPath) {
  ConfigFile f = ConfigFile::parse("[[point]]\nspeed_rpm = 1660\n[[point]]\nspeed_rpm = 2500\nextra = 1\n", "c.toml");
  auto points = f.root().tables("point");
  ASSERT_EQ(points.size(), 2U);
  EXPECT_EQ(points[0].number("speed_rpm", {600, 6500}), 1660.0);
  points[0].finish();
  EXPECT_EQ(points[1].number("speed_rpm", {600, 6500}), 2500.0);
  try {
    points[1].finish();
    FAIL() << "unknown key not reported";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "c.toml:5:1: point[1].extra: unknown key (known keys: speed_rpm)");
  }
}
