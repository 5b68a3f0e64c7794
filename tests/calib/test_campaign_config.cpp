// Campaign config: the grid expands to maps and shared operating points, seeds depend on the
// point only, fingerprints change with what a result depends on, bad input names its field.
#include <gtest/gtest.h>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/jobs/campaign_config.hpp"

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
}
