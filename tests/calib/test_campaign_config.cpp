// Campaign config: the grid expands to maps and shared operating points, seeds depend on the
// point only, fingerprints change with what a result depends on, bad input names its field; the
// bench settings have one range in every reader and the algorithms' constraints are checked
// when a job file is read, by the algorithms' own check.
#include <gtest/gtest.h>

#include <filesystem>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/jobs/campaign_config.hpp"
#include "amtcal/calib/jobs/compare_job.hpp"
#include "amtcal/calib/jobs/optimize_job.hpp"
#include "amtcal/calib/jobs/tune_job.hpp"
#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/sil/scenario.hpp"

using namespace amtcal::calib;
using namespace amtcal::calib::jobs;

namespace {

CampaignSettings parse(const std::string& text) {
  ConfigFile f = ConfigFile::parse(text, "c.toml");
  return read_campaign_settings(f);
}

std::string error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "ok";
}

const char* kAll = R"([campaign]
name = "all"
[[campaign.maps]]
shifts = ["all-upshifts"]
kinds = ["power", "overrun"]
shift_speed_rpm = [1500, 2500, 3500]
[[campaign.maps]]
shifts = ["all-downshifts"]
kinds = ["power", "overrun"]
shift_speed_rpm = [1200, 2000]
)";

}  // namespace

TEST(CampaignConfig, EveryNeighbouringShiftBothKindsAndSharedOperatingPoints) {
  const CampaignSettings s = parse(kAll);
  ASSERT_EQ(s.maps.size(), 16U);  // 4 up + 4 down, power and overrun each
  EXPECT_EQ(s.maps[0].name(), "shift_1_2_power_upshift");
  EXPECT_EQ(s.maps[1].name(), "shift_1_2_overrun_upshift");
  EXPECT_EQ(s.maps[8].name(), "shift_5_4_power_downshift");
  EXPECT_EQ(s.maps[15].name(), "shift_2_1_overrun_downshift");
  // The clutch-open bench does not see the kind: power and overrun share the points.
  EXPECT_EQ(s.points.size(), 4U * 3U + 4U * 2U);
  EXPECT_EQ(s.points[0].id(), "1-2_1500rpm");
  const SyncBenchSetup b = s.bench_for(s.points[0]);
  EXPECT_EQ(b.from_gear, 1);
  EXPECT_EQ(b.to_gear, 2);
  EXPECT_EQ(b.input_shaft_speed_rpm, 1500.0);
  EXPECT_EQ(s.optimizer.algorithm, "mlia-gp-hm");
}

TEST(CampaignConfig, PointSeedsDependOnThePointAndAttemptNotOnTheGrid) {
  const CampaignSettings all = parse(kAll);
  const CampaignSettings one = parse(R"([campaign]
name = "one"
[[campaign.maps]]
shifts = ["3-4"]
kinds = ["power"]
shift_speed_rpm = [2500, 3500]
)");
  const CampaignPoint p{3, 4, 2500.0};
  EXPECT_EQ(all.point_seed(p, 0), one.point_seed(p, 0));
  EXPECT_NE(all.point_seed(p, 0), all.point_seed(p, 1));
  EXPECT_NE(all.point_seed(p, 0), all.point_seed(CampaignPoint{3, 4, 3500.0}, 0));
  // The name is not part of a result, the seed and the budget are.
  EXPECT_EQ(all.fingerprint(p), one.fingerprint(p));
  CampaignSettings other = one;
  other.optimizer.max_evaluations = 99;
  EXPECT_NE(other.fingerprint(p), one.fingerprint(p));
  other = one;
  other.seed = 2;
  EXPECT_NE(other.point_seed(p, 0), one.point_seed(p, 0));
}

TEST(CampaignConfig, RoadGradeInPercentBecomesAnAngle) {
  const CampaignSettings s = parse(R"([campaign]
name = "slope"
[[campaign.maps]]
shifts = ["1-2"]
kinds = ["power"]
shift_speed_rpm = [1500, 2500]
[bench]
road_grade_pct = 10
)");
  EXPECT_NEAR(s.bench.road_grade_rad, 0.0996686525, 1e-9);  // atan(0.1)
}

TEST(CampaignConfig, BadInputNamesFileLineAndField) {
  const std::string head = "[campaign]\nname = \"x\"\n[[campaign.maps]]\n";
  EXPECT_NE(error_of(head + "shifts = [\"1-2\", \"1-2\"]\nkinds = [\"power\"]\nshift_speed_rpm = [1500, 2500]\n")
                .find("shift_1_2_power_upshift is listed twice"),
            std::string::npos);
  EXPECT_NE(
      error_of(head + "shifts = [\"1-6\"]\nkinds = [\"power\"]\nshift_speed_rpm = [1500, 2500]\n").find("c.toml:4:"),
      std::string::npos);
  EXPECT_NE(error_of(head + "shifts = [\"1-2\"]\nkinds = [\"power\"]\nshift_speed_rpm = [2500, 1500]\n")
                .find("campaign.maps[0].shift_speed_rpm: breakpoints must increase strictly"),
            std::string::npos)
      << error_of(head + "shifts = [\"1-2\"]\nkinds = [\"power\"]\nshift_speed_rpm = [2500, 1500]\n");
  EXPECT_NE(error_of(head + "shifts = [\"1-2\"]\nkinds = [\"coast\"]\nshift_speed_rpm = [1500, 2500]\n").find("kinds"),
            std::string::npos);
  EXPECT_NE(
      error_of(head + "shifts = [\"1-2\"]\nkinds = [\"power\"]\nshift_speed_rpm = [1500]\n").find("shift_speed_rpm"),
      std::string::npos);
  EXPECT_NE(
      error_of(head +
               "shifts = [\"1-2\"]\nkinds = [\"power\"]\nshift_speed_rpm = [1500, 2500]\n[optimizer]\npopulation = 4\n")
          .find("optimizer.population"),
      std::string::npos);
  EXPECT_NE(
      error_of(head +
               "shifts = [\"1-2\"]\nkinds = [\"power\"]\nshift_speed_rpm = [1500, 2500]\n[optimizer]\npopulaton = 20\n")
          .find("populaton"),
      std::string::npos);
  EXPECT_NE(error_of("[campaign]\nname = \"x\"\n").find("maps"), std::string::npos);
  // The name is quoted in the DCM (no escapes there) and is a metadata line of every map.
  for (const char* name : {"a \\\"quoted\\\" run", "back\\\\slash", "tab\\there"}) {
    EXPECT_NE(error_of(std::string("[campaign]\nname = \"") + name + "\"\n").find("campaign.name"), std::string::npos)
        << name;
  }
}

namespace {

/// What a reader says about a job file: "ok" or the InputError's text.
template <class Read>
std::string reader_error(const std::string& text, const std::string& name, Read read) {
  try {
    ConfigFile f = ConfigFile::parse(text, name);
    (void)read(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "ok";
}

const std::string kCampaignHead =
    "[campaign]\nname = \"x\"\n[[campaign.maps]]\nshifts = [\"1-2\"]\nkinds = [\"power\"]\n";

std::string campaign(const std::string& speeds, const std::string& tables) {
  return reader_error(kCampaignHead + "shift_speed_rpm = " + speeds + "\n" + tables, "c.toml",
                      [](ConfigFile& f) { return read_campaign_settings(f); });
}
std::string optimize(const std::string& tables) {
  return reader_error("[optimize]\nseed = 1\n" + tables, "o.toml",
                      [](ConfigFile& f) { return read_optimize_settings(f); });
}
std::string compare(const std::string& compare_keys) {
  return reader_error("[compare]\nproblems = [\"zdt1-3\"]\nseeds = [1]\nequal_generations = 1\n" + compare_keys,
                      "cmp.toml", [](ConfigFile& f) { return read_compare_settings(f); });
}
std::string tune(const std::string& bench) {
  return reader_error("[tune]\n" + bench, "t.toml", [](ConfigFile& f) { return read_tune_settings(f); });
}
std::string scenario(const std::string& tables) {
  try {
    (void)parse_scenario("[scenario]\nname = \"s\"\nkind = \"synchronizer-shift\"\n" + tables, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "ok";
}

}  // namespace

TEST(CampaignConfig, BenchSettingsHaveOneRangeInEveryReader) {
  // Just inside the shared ranges: accepted by every reader.
  EXPECT_EQ(
      campaign("[100, 7000]", "[bench]\naccumulator_pressure_bar = 5\nsettle_ms = 5000\n[shift]\ntail_ms = 5000\n"),
      "ok");
  EXPECT_EQ(optimize("[operating_point]\ninput_shaft_speed_rpm = 7000\naccumulator_pressure_bar = 60\nsettle_ms = "
                     "5000\nbattery_voltage_V = 6\n[controller]\ntail_ms = 5000\n"),
            "ok");
  EXPECT_EQ(scenario("[bench]\ninput_shaft_speed_rpm = 7000\naccumulator_pressure_bar = 60\nsettle_ms = 5000\n"), "ok");
  // Just outside: the same range in every message, at the value's line and column.
  const std::string speed = "7001 is out of range (allowed 100 .. 7000)";
  EXPECT_EQ(campaign("[1500, 7001]", ""), "c.toml:6:26: campaign.maps[0].shift_speed_rpm[1]: " + speed);
  EXPECT_EQ(optimize("[operating_point]\ninput_shaft_speed_rpm = 7001\n"),
            "o.toml:4:25: operating_point.input_shaft_speed_rpm: " + speed);
  EXPECT_EQ(tune("[tune.bench]\ninput_shaft_speed_rpm = 7001\n"),
            "t.toml:3:25: tune.bench.input_shaft_speed_rpm: " + speed);
  EXPECT_EQ(scenario("[bench]\ninput_shaft_speed_rpm = 7001\n"), "s.toml:5:25: bench.input_shaft_speed_rpm: " + speed);
  const std::string pressure = "61 is out of range (allowed 5 .. 60)";
  EXPECT_EQ(campaign("[1500, 2500]", "[bench]\naccumulator_pressure_bar = 61\n"),
            "c.toml:8:28: bench.accumulator_pressure_bar: " + pressure);
  EXPECT_EQ(optimize("[operating_point]\naccumulator_pressure_bar = 61\n"),
            "o.toml:4:28: operating_point.accumulator_pressure_bar: " + pressure);
  EXPECT_EQ(tune("[tune.bench]\naccumulator_pressure_bar = 61\n"),
            "t.toml:3:28: tune.bench.accumulator_pressure_bar: " + pressure);
  EXPECT_EQ(scenario("[bench]\naccumulator_pressure_bar = 61\n"),
            "s.toml:5:28: bench.accumulator_pressure_bar: " + pressure);
  const std::string settle = "5001 is out of range (allowed 1 .. 5000)";
  EXPECT_EQ(campaign("[1500, 2500]", "[bench]\nsettle_ms = 5001\n"), "c.toml:8:13: bench.settle_ms: " + settle);
  EXPECT_EQ(optimize("[operating_point]\nsettle_ms = 5001\n"), "o.toml:4:13: operating_point.settle_ms: " + settle);
  EXPECT_EQ(scenario("[bench]\nsettle_ms = 5001\n"), "s.toml:5:13: bench.settle_ms: " + settle);
  const std::string tail = "5001 is out of range (allowed 0 .. 5000)";
  EXPECT_EQ(campaign("[1500, 2500]", "[shift]\ntail_ms = 5001\n"), "c.toml:8:11: shift.tail_ms: " + tail);
  EXPECT_EQ(optimize("[controller]\ntail_ms = 5001\n"), "o.toml:4:11: controller.tail_ms: " + tail);
  EXPECT_EQ(tune("tail_ms = 5001\n"), "t.toml:2:11: tune.tail_ms: " + tail);
  EXPECT_EQ(scenario("[shift]\ntail_ms = 5001\n"), "s.toml:5:11: shift.tail_ms: " + tail);
  const std::string battery = "5.9 is out of range (allowed 6 .. 16)";
  EXPECT_EQ(campaign("[1500, 2500]", "[bench]\nbattery_voltage_V = 5.9\n"),
            "c.toml:8:21: bench.battery_voltage_V: " + battery);
  EXPECT_EQ(optimize("[operating_point]\nbattery_voltage_V = 5.9\n"),
            "o.toml:4:21: operating_point.battery_voltage_V: " + battery);
}

TEST(CampaignConfig, AlgorithmConstraintsAreCheckedWhenReadByTheAlgorithmsOwnCheck) {
  // The message of the readers is the algorithm's own (run_moo throws it when it starts).
  const auto run_error = [](opt::MooAlgorithm a, std::size_t population) {
    const opt::BenchmarkProblem bp = opt::make_benchmark("zdt1-3");
    opt::BatchEvaluator evaluator(*bp.problem, 1);
    opt::RunControl rc;
    rc.max_generations = 1;
    try {
      (void)opt::run_moo(a, evaluator, population, opt::MutationPreset::one_over_n, rc);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(ran)");
  };
  const std::string odd = run_error(opt::MooAlgorithm::nsga2, 7);
  EXPECT_EQ(odd, "NSGA-II setting population must be even and >= 4");
  const std::string no_active = run_error(opt::MooAlgorithm::mlia_gp_hm, 4);
  EXPECT_EQ(no_active, "MLIA setting n_active must be in [1, n_dominant]");
  EXPECT_EQ(run_error(opt::MooAlgorithm::nnia, 4), "NNIA setting n_active must be in [1, n_dominant]");

  EXPECT_EQ(campaign("[1500, 2500]", "[optimizer]\nalgorithm = \"nsga2\"\npopulation = 7\n"),
            "c.toml:9:14: optimizer.population: nsga2 cannot run with population 7 (nD = nC = population, nA = "
            "population / 5): " +
                odd);
  EXPECT_EQ(campaign("[1500, 2500]", "[optimizer]\npopulation = 4\n"),
            "c.toml:8:14: optimizer.population: mlia-gp-hm cannot run with population 4 (nD = nC = population, nA = "
            "population / 5): " +
                no_active);
  EXPECT_EQ(campaign("[1500, 2500]", "[optimizer]\nalgorithm = \"nsga2\"\npopulation = 8\n"), "ok");
  EXPECT_EQ(compare("algorithms = [\"nsga2\", \"mlia-gp-hm\"]\npopulation = 4\n"),
            "cmp.toml:6:14: compare.population: mlia-gp-hm cannot run with population 4 (nD = nC = population, nA = "
            "population / 5): " +
                no_active);
  EXPECT_EQ(compare("algorithms = [\"nsga2\", \"mlia-gp-hm\"]\npopulation = 6\n"), "ok");
  EXPECT_EQ(optimize("algorithm = \"spea2\"\npopulation = 9\n"),
            "o.toml:4:14: optimize.population: spea2 cannot run with population 9 (nD = nC = population, nA = "
            "population / 5): SPEA2 setting population must be even and >= 2");
  // What the check accepts runs.
  EXPECT_EQ(opt::moo_settings_error(opt::MooAlgorithm::mlia_gp_hm, 5, opt::MutationPreset::one_over_n), "");
  EXPECT_EQ(run_error(opt::MooAlgorithm::mlia_gp_hm, 5), "(ran)");
}

TEST(CampaignConfig, ShippedCampaignAndCompareConfigsPassTheReadersChecks) {
  namespace fs = std::filesystem;
  std::size_t read = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(AMTCAL_SOURCE_DIR) / "configs")) {
    const std::string name = e.path().filename().string();
    ConfigFile f = ConfigFile::load(e.path());
    if (name.rfind("campaign_", 0) == 0) {
      EXPECT_NO_THROW((void)read_campaign_settings(f)) << name;
      ++read;
    } else if (name.rfind("compare_", 0) == 0) {
      EXPECT_NO_THROW((void)read_compare_settings(f)) << name;
      ++read;
    }
  }
  EXPECT_GE(read, 8U);  // 2 campaigns, 6 comparisons
}
