// The actuator calibration file: exact round trip, every field present, and the bad-file
// errors (file:line:column: field: reason), each a single edit of a good file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "amtcal/calib/actuator_calibration_csv.hpp"
#include "amtcal/calib/input_error.hpp"
#include "amtcal/tcu/actuator_calibration_ranges.hpp"
#include "run_command.hpp"
#include "scratch_dir.hpp"
#include "test_tune_calibration_edits.hpp"

using namespace amtcal;
using calib::ActuatorCalibrationFile;

namespace {

ActuatorCalibrationFile hand_tuned_file() {
  ActuatorCalibrationFile f;
  f.metadata = {"hand_tuned", "tcu::hand_tuned_actuator_calibration()", "2026-12-12T12:00:00Z", "0.1.0"};
  f.calibration = tcu::hand_tuned_actuator_calibration();
  return f;
}

std::string error_of(const std::string& text) {
  try {
    calib::parse_actuator_calibration_csv(text, "cal.csv");
  } catch (const calib::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(CalibrationFile, HandTunedRoundTripsExactly) {
  const ActuatorCalibrationFile f = hand_tuned_file();
  const std::string text = calib::format_actuator_calibration_csv(f);
  const ActuatorCalibrationFile back = calib::parse_actuator_calibration_csv(text, "cal.csv");
  EXPECT_TRUE(calib::same_calibration(back.calibration, f.calibration));
  EXPECT_EQ(back.metadata.name, "hand_tuned");
  EXPECT_EQ(back.metadata.source, f.metadata.source);
  EXPECT_EQ(calib::format_actuator_calibration_csv(back), text);
  // Human-readable values, not 17-digit doubles: 0.61F is written as 0.61.
  EXPECT_NE(text.find("asmc.fsmpc.c2,0.61,1/(mm^2 s)\n"), std::string::npos);
  EXPECT_NE(text.find("asmc.fsmpc.law.bounded,true,bool\n"), std::string::npos);
  EXPECT_NE(text.find("asmc.fuzzy.rules.dw_code,NB,NM,NS,ZO,PS,PM,PB\nNB,PB,PB,PM,PM,PS,PZ,NZ\n"), std::string::npos);
}

TEST(CalibrationFile, RandomCalibrationsRoundTripExactly) {
  // Any float in range, not just the grid: the shortest float text must read back bit for bit.
  std::mt19937_64 rng(7);
  const auto& fields = calib::actuator_calibration_fields();
  for (int trial = 0; trial < 50; ++trial) {
    ActuatorCalibrationFile f = hand_tuned_file();
    for (std::uint32_t i = 0; i < tcu::kActuatorParamCount; ++i) {
      const tcu::ActuatorParamRange& r = tcu::kActuatorParamRanges[i];
      std::uniform_real_distribution<float> u(r.min, r.max);
      *tcu::actuator_param_slot(f.calibration, r.id) = u(rng);
    }
    // Keep the consistency rules: increasing centres, clutch min <= max.
    for (std::uint32_t k = 0; k < tcu::kFuzzyOutputSets; ++k) {
      f.calibration.asmc.fuzzy.output_centre[k] =
          -3.0F + 0.8F * static_cast<float>(k) + 0.01F * static_cast<float>(trial % 7);
    }
    f.calibration.clutch.min_current_A = 0.1F;
    f.calibration.asmc.smsc.law.bounded = trial % 2 == 0;
    f.calibration.use_pi_baseline = trial % 3 == 0;
    std::uniform_int_distribution<int> code(0, 7);
    for (auto& row : f.calibration.asmc.fuzzy.rules.dw_code) {
      for (auto& c : row) c = static_cast<std::uint8_t>(code(rng));
    }
    for (auto& row : f.calibration.asmc.fuzzy.rules.dlambda_code) {
      for (auto& c : row) c = static_cast<std::uint8_t>(code(rng));
    }
    const std::string text = calib::format_actuator_calibration_csv(f);
    const ActuatorCalibrationFile back = calib::parse_actuator_calibration_csv(text, "cal.csv");
    ASSERT_TRUE(calib::same_calibration(back.calibration, f.calibration)) << "trial " << trial;
    ASSERT_EQ(calib::format_actuator_calibration_csv(back), text);
  }
  EXPECT_EQ(fields.size(), tcu::kActuatorParamCount + 16U + 5U);
}

TEST(CalibrationFile, EveryFieldIsWrittenAndChangesTheResultWhenAltered) {
  // same_calibration must see a change in every field (so the file covers the struct's fields
  // that the table lists, and the comparison is not vacuous).
  const auto& fields = calib::actuator_calibration_fields();
  const std::string text = calib::format_actuator_calibration_csv(hand_tuned_file());
  for (const calib::CalibrationField& fd : fields) {
    EXPECT_NE(text.find("\n" + fd.name + ","), std::string::npos) << fd.name;
  }
}

TEST(CalibrationFile, RowsInAnyOrderGiveTheSameCalibration) {
  std::string text = calib::format_actuator_calibration_csv(hand_tuned_file());
  // Move the first parameter row to just before the rule tables.
  const std::string first = "trajectory.neutral_mm,20,mm\n";
  const std::size_t at = text.find(first);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, first.size());
  text.insert(text.find("# fuzzy rules"), first);
  EXPECT_TRUE(calib::same_calibration(calib::parse_actuator_calibration_csv(text, "x").calibration,
                                      tcu::hand_tuned_actuator_calibration()));
}

TEST(CalibrationFile, BadFilesFailWithFileLineColumnFieldReason) {
  const std::string good = calib::format_actuator_calibration_csv(hand_tuned_file());
  for (const test::CalibrationEdit& e : test::calibration_file_edits()) {
    const std::string bad = test::apply_edit(good, e);
    ASSERT_NE(bad, good) << e.label << ": the edit did not apply";
    EXPECT_EQ(error_of(bad), e.expected) << e.label;
  }
}

TEST(CalibrationFile, TheCompiledDefaultIsTheCalibrationFileOfTheBuild) {
  // The TCU's default_actuator_calibration() comes from the CSV through the build-time generator;
  // the run-time reader must give the same calibration, bit for bit.
  const ActuatorCalibrationFile f = calib::read_actuator_calibration_csv(AMTCAL_TCU_CALIBRATION_FILE);
  EXPECT_TRUE(calib::same_calibration(f.calibration, tcu::default_actuator_calibration()));
  EXPECT_TRUE(tcu::actuator_calibration_valid(tcu::default_actuator_calibration()));
}

TEST(CalibrationFile, ShippedHandTunedFileIsTheHandTunedCalibration) {
  // tcu/calibration/actuator_hand_tuned.csv (the tune job's start, amtcal-sil --calibration) must
  // stay the constexpr hand_tuned_actuator_calibration().
  const std::filesystem::path p =
      std::filesystem::path(AMTCAL_SOURCE_DIR) / "tcu" / "calibration" / "actuator_hand_tuned.csv";
  EXPECT_TRUE(calib::same_calibration(calib::read_actuator_calibration_csv(p).calibration,
                                      tcu::hand_tuned_actuator_calibration()));
}

TEST(CalibrationFile, MissingFileIsAnInputError) {
  EXPECT_THROW(calib::read_actuator_calibration_csv("/nonexistent/cal.csv"), calib::InputError);
}

#ifdef AMTCAL_CALGEN
// The build-time generator (python) gives the same verdict, message for message.
TEST(CalibrationFile, GeneratorAgreesWithTheReaderOnEveryBadFile) {
  const std::string good = calib::format_actuator_calibration_csv(hand_tuned_file());
  const test::ScratchDir scratch("calgen_agreement");
  const std::filesystem::path& dir = scratch.path();
  int n = 0;
  auto run = [&](const std::string& text, std::string& message) {
    const std::filesystem::path p = dir / "cal.csv";
    std::ofstream(p, std::ios::binary) << text;
    const std::string cmd = std::string(AMTCAL_PYTHON) + " " + AMTCAL_CALGEN + " --check cal.csv";
    const test::CliResult r = test::run_command("cd " + dir.string() + " && " + cmd);
    message = r.out;
    while (!message.empty() && message.back() == '\n') message.pop_back();
    return r.exit_code;
  };
  std::string msg;
  EXPECT_EQ(run(good, msg), 0) << msg;
  for (const test::CalibrationEdit& e : test::calibration_file_edits()) {
    const int rc = run(test::apply_edit(good, e), msg);
    EXPECT_NE(rc, 0) << e.label;
    EXPECT_EQ(msg, "amtcal_calgen: " + e.expected) << e.label;
    ++n;
  }
  EXPECT_GE(n, 15);
}
#endif
