// amtcal-calib compare: config validation, one row per algorithm x problem x seed x budget,
// deterministic results, and a failed job leaves earlier output untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/jobs/compare_job.hpp"
#include "scratch_dir.hpp"

using namespace amtcal::calib;

namespace {

const char* kSmall = R"([compare]
problems = ["zdt1", "dtlz2"]
algorithms = ["nsga2", "mlia-gp-hm"]
seeds = [1, 2]
population = 20
equal_evaluations = 400
equal_generations = 3
)";

std::string config_error(const std::string& text) {
  try {
    ConfigFile f = ConfigFile::parse(text, "cmp.toml");
    (void)jobs::read_compare_settings(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "ok";
}

std::string without_wall_time(const std::string& csv) {
  // wall_s is the 9th column; everything else must be identical between runs.
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string field;
    int k = 0;
    while (std::getline(ls, field, ',')) {
      if (k++ != 8) out += field + ",";
    }
    out += "\n";
  }
  return out;
}

}  // namespace

TEST(CompareJob, ConfigErrorsNameTheField) {
  EXPECT_EQ(config_error(kSmall), "ok");
  EXPECT_EQ(
      config_error(std::string(kSmall) + "populaton = 3\n"),
      "cmp.toml:8:1: compare.populaton: unknown key (known keys: algorithms, equal_evaluations, equal_generations, "
      "equal_simulations, mutation, population, problems, seeds, threads)");
  EXPECT_EQ(
      config_error("[compare]\nproblems = [\"zdt9\"]\nalgorithms = [\"nsga2\"]\nseeds = [1]\nequal_evaluations = 10\n"),
      "cmp.toml:2:13: compare.problems[0]: 'zdt9' is not one of: zdt1, zdt2, zdt3, zdt4, zdt6, dtlz2, zdt1-3, "
      "sil-shift");
  EXPECT_NE(
      config_error("[compare]\nproblems = [\"zdt1\"]\nalgorithms = [\"nsga3\"]\nseeds = [1]\nequal_evaluations = 10\n")
          .find("cmp.toml:3:15: compare.algorithms[0]: 'nsga3' is not one of: nsga2, spea2, nnia"),
      std::string::npos);
  EXPECT_EQ(config_error("[compare]\nproblems = [\"zdt1\"]\nalgorithms = [\"nsga2\"]\nseeds = [1]\n"),
            "cmp.toml:1: compare.equal_evaluations: set equal_evaluations, equal_simulations and/or equal_generations "
            "(all 0 means no budget)");
  EXPECT_EQ(config_error(
                "[compare]\nproblems = [\"zdt1\"]\nalgorithms = [\"nsga2\"]\nseeds = [1.5]\nequal_evaluations = 10\n"),
            "cmp.toml:4:10: compare.seeds[0]: expected an integer, found a floating-point number (allowed 0 .. "
            "9223372036854775807)");
}

TEST(CompareJob, OneRowPerRunBothBudgetsAndDeterministic) {
  ConfigFile f = ConfigFile::parse(kSmall, "cmp.toml");
  const jobs::CompareSettings s = jobs::read_compare_settings(f);
  const jobs::CompareOutcome a = jobs::run_compare(s, {});
  ASSERT_EQ(a.records.size(), 2U * 2U * 2U * 2U);  // problems x algorithms x seeds x budgets
  for (const jobs::CompareRecord& r : a.records) {
    if (r.budget == "evaluations=400") {
      EXPECT_EQ(r.row.evaluations, 400U) << r.row.algorithm;  // the budget is exact
    } else {
      EXPECT_EQ(r.budget, "generations=3");
      EXPECT_EQ(r.generations, 3U);
    }
    EXPECT_GE(r.hv_fraction, 0.0);  // a tiny budget may leave the front outside the reference box
    EXPECT_LE(r.hv_fraction, 1.0 + 1e-9);
    EXPECT_GE(r.row.igd, 0.0);
  }
  const std::string csv = jobs::format_compare_csv(a.records);
  EXPECT_EQ(
      csv.substr(0, csv.find('\n', csv.find('\n') + 1)),
      "# amtcal-compare 1 (docs/MOO.md)\n"
      "algorithm,problem,seed,evaluations,hypervolume,igd,convergence,coverage,wall_s,budget,generations,hv_fraction,"
      "simulations");
  const jobs::CompareOutcome b = jobs::run_compare(s, {});
  EXPECT_EQ(without_wall_time(jobs::format_compare_csv(b.records)), without_wall_time(csv));
  EXPECT_NE(a.summary.find("zdt1 at equal evaluations"), std::string::npos);
  EXPECT_NE(a.summary.find("dtlz2 at equal generations"), std::string::npos);
  EXPECT_NE(a.summary.find("reference point: 1.1"), std::string::npos);
}

TEST(CompareJob, OutputsAreWrittenOnlyForAFinishedJob) {
  const amtcal::test::ScratchDir scratch("compare");
  const auto dir = scratch / "out";
  jobs::CompareOutcome outcome;
  outcome.summary = "first\n";
  jobs::write_compare_outputs(dir, outcome, "# config\n");
  EXPECT_TRUE(std::filesystem::exists(dir / "compare.csv"));
  std::ifstream in(dir / "summary.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "first");
  // A bad config fails before anything runs or is written: summary.txt keeps its content.
  EXPECT_NE(config_error("[compare]\nproblems = 3\n"), "ok");
  std::ifstream again(dir / "summary.txt");
  std::getline(again, line);
  EXPECT_EQ(line, "first");
}
