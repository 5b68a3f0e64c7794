// Trajectory map files: exact round trip, DCM export, run-time loading into the TCU's table
// view, and the same verdict as the build-time generator on every fixture.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/map_csv.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "text_file.hpp"

using namespace amtcal;
using calib::TrajectoryMapFile;

namespace {

using amtcal::test::read_text;

const std::filesystem::path kFixtures = AMTCAL_MAP_FIXTURES;

// A small DCM reader for the test: label -> (x, y, values row-major by y).
struct DcmEntry {
  std::string kind;
  std::vector<double> x, y, w;
};
std::map<std::string, DcmEntry> parse_dcm(const std::string& text) {
  std::map<std::string, DcmEntry> out;
  std::istringstream in(text);
  std::string line, current;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "KENNLINIE" || word == "KENNFELD") {
      ls >> current;
      out[current].kind = word;
    } else if (word == "END") {
      current.clear();
    } else if (!current.empty() && (word == "ST/X" || word == "ST/Y" || word == "WERT")) {
      std::vector<double>& dst = word == "ST/X" ? out[current].x : (word == "ST/Y" ? out[current].y : out[current].w);
      std::string v;
      while (ls >> v) dst.push_back(std::get<double>(calib::parse_finite_double(v)));
    }
  }
  return out;
}

}  // namespace

TEST(MapCsv, GoodFileReadsAndRoundTripsExactly) {
  const TrajectoryMapFile m = calib::read_map_csv(kFixtures / "good_2d.csv");
  EXPECT_EQ(m.gear_from, 2);
  EXPECT_EQ(m.gear_to, 3);
  EXPECT_EQ(m.kind, tcu::ShiftKind::PowerUpshift);
  EXPECT_EQ(m.x_shift_speed_rpm, (std::vector<double>{1500, 2500}));
  EXPECT_EQ(m.y_input_torque_Nm, (std::vector<double>{20, 80}));
  EXPECT_EQ(m.criteria_columns, (std::vector<std::string>{"tsyn_ms", "D_m_s3"}));
  EXPECT_EQ(m.at(tcu::DrivingMode::Middle, 1, 0).t1_ms, 128.0);  // row "1500,80,middle,128,..."
  EXPECT_EQ(m.at(tcu::DrivingMode::Sport, 0, 1).criteria[1], 1.25);

  const TrajectoryMapFile back = calib::parse_map_csv(calib::format_map_csv(m), "again.csv");
  ASSERT_EQ(back.cells.size(), m.cells.size());
  for (std::size_t i = 0; i < m.cells.size(); ++i) {
    EXPECT_EQ(back.cells[i].t1_ms, m.cells[i].t1_ms);
    EXPECT_EQ(back.cells[i].t3_ms, m.cells[i].t3_ms);
    EXPECT_EQ(back.cells[i].criteria, m.cells[i].criteria);
  }
  EXPECT_EQ(back.name, m.name);
  EXPECT_EQ(back.source, m.source);
}

TEST(MapCsv, NumbersThatAreNotShortDecimalsRoundTripExactly) {
  TrajectoryMapFile m = calib::read_map_csv(kFixtures / "good_2d.csv");
  m.cells[3].t2_ms = 1.0 / 3.0 * 300.0 + 1e-9;
  m.cells[5].criteria[1] = 0.1 + 0.2;
  const TrajectoryMapFile back = calib::parse_map_csv(calib::format_map_csv(m), "again.csv");
  EXPECT_EQ(back.cells[3].t2_ms, m.cells[3].t2_ms);
  EXPECT_EQ(back.cells[5].criteria[1], m.cells[5].criteria[1]);
}

TEST(MapCsv, BomAndCrlfAreAccepted) {
  const TrajectoryMapFile a = calib::read_map_csv(kFixtures / "good_2d.csv");
  const TrajectoryMapFile b = calib::read_map_csv(kFixtures / "good_bom_crlf.csv");
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) EXPECT_EQ(a.cells[i].t1_ms, b.cells[i].t1_ms);
}

TEST(MapCsv, BytesThatAreNotUtf8AreRejectedAtTheirLineAndColumn) {
  const std::string good = read_text(kFixtures / "good_2d.csv");
  // The bytes go at the end of line 2, the map's name.
  const std::size_t line2 = good.find('\n') + 1;
  const std::size_t eol = good.find('\n', line2);
  const auto with = [&](const std::string& bytes) { return good.substr(0, eol) + " " + bytes + good.substr(eol); };
  const std::size_t space_column = eol - line2 + 1;
  // Valid UTF-8 of 2, 3 and 4 bytes (e acute, euro sign, U+1F600) is accepted.
  EXPECT_EQ(calib::parse_map_csv(with("\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), "m.csv").cells.size(),
            calib::parse_map_csv(good, "m.csv").cells.size());
  // A lone continuation byte, Latin-1, an overlong '/', a UTF-16 surrogate, above U+10FFFF, cut short.
  for (const std::string bad : {"\x80", "caf\xE9", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82"}) {
    try {
      (void)calib::parse_map_csv(with(bad), "m.csv");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const calib::InputError& e) {
      const std::size_t at = space_column + (bad.rfind("caf", 0) == 0 ? 4 : 1);
      EXPECT_NE(std::string(e.what()).find("m.csv:2:" + std::to_string(at) + ": not UTF-8 text (byte 0x"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(MapCsv, EveryBadFixtureFailsWithTheMessageTheGeneratorGives) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kFixtures)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bad_", 0) != 0 || entry.path().extension() != ".csv") continue;
    std::string expected = read_text(std::filesystem::path(entry.path()).replace_extension(".expected"));
    while (!expected.empty() && expected.back() == '\n') expected.pop_back();
    try {
      (void)calib::parse_map_csv(read_text(entry.path()), name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const calib::InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected) << name;
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(MapCsv, DcmExportParsesBackToTheSameValues) {
  const TrajectoryMapFile m = calib::read_map_csv(kFixtures / "good_2d.csv");
  const auto dcm = parse_dcm(calib::format_dcm({m}));
  ASSERT_EQ(dcm.size(), 9U);  // 3 modes x t1, t2, t3
  const DcmEntry& e = dcm.at("shift_2_3_power_upshift_middle_t1_ms");
  EXPECT_EQ(e.kind, "KENNFELD");
  EXPECT_EQ(e.x, m.x_shift_speed_rpm);
  EXPECT_EQ(e.y, m.y_input_torque_Nm);
  ASSERT_EQ(e.w.size(), 4U);
  for (std::size_t iy = 0; iy < 2; ++iy) {
    for (std::size_t ix = 0; ix < 2; ++ix) EXPECT_EQ(e.w[iy * 2 + ix], m.at(tcu::DrivingMode::Middle, iy, ix).t1_ms);
  }
  // A curve (no torque axis) becomes a KENNLINIE.
  const TrajectoryMapFile curve =
      calib::read_map_csv(std::filesystem::path(AMTCAL_SOURCE_DIR) / "tcu/maps/thesis_1_2_power_upshift.csv");
  const auto dcm2 = parse_dcm(calib::format_dcm({curve}));
  const DcmEntry& s = dcm2.at("shift_1_2_power_upshift_sport_t2_ms");
  EXPECT_EQ(s.kind, "KENNLINIE");
  EXPECT_EQ(s.w, (std::vector<double>{84, 84}));
}

TEST(MapCsv, LoadedMapsInterpolateLikeTheFileSays) {
  const TrajectoryMapFile m = calib::read_map_csv(kFixtures / "good_2d.csv");
  const calib::LoadedTrajectoryMaps loaded({m});
  tcu::TrajectoryDurations d{};
  ASSERT_TRUE(tcu::lookup_trajectory(loaded.set(), tcu::Gear::Second, tcu::Gear::Third, tcu::ShiftKind::PowerUpshift,
                                     tcu::DrivingMode::Comfort, 2000.0F, 50.0F, d));
  // Bilinear between 202, 212 (y 20) and 208, 218 (y 80): at the centre (202+212+208+218)/4 = 210.
  EXPECT_FLOAT_EQ(d.t1_ms, 210.0F);
  EXPECT_FLOAT_EQ(d.t2_ms, 220.0F);
  EXPECT_FALSE(tcu::lookup_trajectory(loaded.set(), tcu::Gear::Third, tcu::Gear::Fourth, tcu::ShiftKind::PowerUpshift,
                                      tcu::DrivingMode::Comfort, 2000.0F, 50.0F, d));
}

TEST(MapCsv, TheCompiledInMapsAreTheShippedCsv) {
  const TrajectoryMapFile m =
      calib::read_map_csv(std::filesystem::path(AMTCAL_SOURCE_DIR) / "tcu/maps/thesis_1_2_power_upshift.csv");
  const tcu::TrajectoryMapSet& compiled = tcu::compiled_trajectory_maps();
  for (tcu::DrivingMode mode : {tcu::DrivingMode::Comfort, tcu::DrivingMode::Middle, tcu::DrivingMode::Sport}) {
    for (std::size_t ix = 0; ix < m.x_count(); ++ix) {
      tcu::TrajectoryDurations d{};
      ASSERT_TRUE(tcu::lookup_trajectory(compiled, tcu::Gear::First, tcu::Gear::Second, tcu::ShiftKind::PowerUpshift,
                                         mode, static_cast<float>(m.x_shift_speed_rpm[ix]), 0.0F, d));
      EXPECT_EQ(d.t1_ms, static_cast<float>(m.at(mode, 0, ix).t1_ms));
      EXPECT_EQ(d.t2_ms, static_cast<float>(m.at(mode, 0, ix).t2_ms));
      EXPECT_EQ(d.t3_ms, static_cast<float>(m.at(mode, 0, ix).t3_ms));
    }
  }
}
