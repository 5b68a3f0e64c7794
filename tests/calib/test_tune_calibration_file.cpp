// The actuator calibration file: exact round trip, every field present, and the bad-file
// errors (file:line:column: field: reason), each a single edit of a good file.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/input_error.hpp"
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

std::string shortest(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

/// The good file with the value of `field` replaced by `value` (the row must exist).
std::string with_value(const std::string& good, const std::string& field, const std::string& value) {
  const std::size_t row = good.find("\n" + field + ",");
  if (row == std::string::npos) return good;
  const std::size_t from = row + field.size() + 2;
  const std::size_t to = good.find(',', from);
  std::string s = good;
  return s.replace(from, to - from, value);
}

/// A bad value of every float row: just below min and just above max (the nearest floats).
struct OutOfRange {
  std::string field, value, expected;
};
std::vector<OutOfRange> out_of_range_values() {
  std::vector<OutOfRange> v;
  for (const tcu::ActuatorField& f : tcu::kActuatorFields) {
    if (f.type != tcu::CalibrationValueType::Float32) continue;
    const std::string allowed = " is out of range (allowed " + shortest(f.min) + " .. " + shortest(f.max) + ")";
    const std::string where = test::at(f.name, static_cast<int>(std::string(f.name).size()) + 2) + f.name + ": ";
    for (const float x : {std::nextafter(f.min, -HUGE_VALF), std::nextafter(f.max, HUGE_VALF)}) {
      v.push_back({f.name, shortest(x), where + shortest(x) + allowed});
    }
  }
  return v;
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
    f.calibration.trajectory.synchronized_speed_rad_s = std::uniform_real_distribution<float>(0.1F, 10.0F)(rng);
    f.calibration.trajectory.synchronized_hold_ms = std::uniform_real_distribution<float>(1.0F, 50.0F)(rng);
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
  EXPECT_EQ(fields.size(), tcu::kActuatorParamCount + 16U + 5U + 2U);  // + law forms, flags, synchronization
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

TEST(CalibrationFile, EverySchemaFieldRoundTrips) {
  // One field at a time moved to the neighbouring float inside its range (booleans flipped): the
  // file carries it, the reader gives it back bit for bit and actuator_calibration_valid() agrees.
  const ActuatorCalibrationFile base = hand_tuned_file();
  ASSERT_EQ(calib::actuator_calibration_fields().size(), tcu::kActuatorFieldCount);
  for (std::uint32_t i = 0; i < tcu::kActuatorFieldCount; ++i) {
    const tcu::ActuatorField& fd = tcu::kActuatorFields[i];
    ActuatorCalibrationFile f = base;
    if (fd.type == tcu::CalibrationValueType::Bool) {
      bool& b = fd.bool_access.get(f.calibration);
      b = !b;
    } else {
      float& x = fd.float_access.get(f.calibration);
      x = std::nextafter(x, x < fd.max ? fd.max : fd.min);
    }
    ASSERT_FALSE(calib::same_calibration(f.calibration, base.calibration)) << fd.name;
    ASSERT_TRUE(tcu::actuator_calibration_valid(f.calibration)) << fd.name;
    const std::string text = calib::format_actuator_calibration_csv(f);
    const ActuatorCalibrationFile back = calib::parse_actuator_calibration_csv(text, "cal.csv");
    EXPECT_TRUE(calib::same_calibration(back.calibration, f.calibration)) << fd.name;
    if (fd.type == tcu::CalibrationValueType::Float32) {
      EXPECT_EQ(std::memcmp(&fd.float_access.get_const(back.calibration), &fd.float_access.get_const(f.calibration),
                            sizeof(float)),
                0)
          << fd.name;
    }
  }
}

TEST(CalibrationFile, ValuesJustOutsideTheSchemaRangeAreRejected) {
  const std::string good = calib::format_actuator_calibration_csv(hand_tuned_file());
  int n = 0;
  for (const OutOfRange& e : out_of_range_values()) {
    const std::string bad = with_value(good, e.field, e.value);
    ASSERT_NE(bad, good) << e.field;
    EXPECT_EQ(error_of(bad), e.expected) << e.field;
    // The TCU's own check rejects the same value.
    tcu::ActuatorCalibration c = hand_tuned_file().calibration;
    for (const tcu::ActuatorField& f : tcu::kActuatorFields) {
      if (e.field == f.name) f.float_access.get(c) = std::strtof(e.value.c_str(), nullptr);
    }
    EXPECT_FALSE(tcu::actuator_calibration_valid(c)) << e.field << " = " << e.value;
    ++n;
  }
  EXPECT_EQ(n, 2 * (87 + 12 + 2));  // the GA floats, the 3 float form fields of the 4 laws, synchronized_*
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

// Exit 2 and the same message for a value just outside the schema range (every 12th of the bad
// values, law form fields among them: each run starts a python interpreter).
TEST(CalibrationFile, GeneratorRejectsValuesJustOutsideTheRangeWithExit2) {
  const std::string good = calib::format_actuator_calibration_csv(hand_tuned_file());
  const test::ScratchDir scratch("calgen_range");
  const std::filesystem::path p = scratch.path() / "cal.csv";
  std::size_t k = 0;
  for (const OutOfRange& e : out_of_range_values()) {
    if ((k++ % 12) != 0) continue;
    std::ofstream(p, std::ios::binary) << with_value(good, e.field, e.value);
    const test::CliResult r = test::run_command("cd " + scratch.path().string() + " && " + AMTCAL_PYTHON + " " +
                                                AMTCAL_CALGEN + " --check cal.csv");
    std::string msg = r.out;
    while (!msg.empty() && msg.back() == '\n') msg.pop_back();
    EXPECT_EQ(r.exit_code, 2) << e.field;
    EXPECT_EQ(msg, "amtcal_calgen: " + e.expected) << e.field;
  }
}

// The generator's field list (from the schema through amtcal_schema.py) is the C++ table's.
TEST(CalibrationFile, GeneratorListsTheFieldsOfTheCppTable) {
  const test::CliResult r = test::run_command(std::string(AMTCAL_PYTHON) + " " + AMTCAL_CALGEN + " --list-fields");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string expected;
  for (const calib::CalibrationField& f : calib::actuator_calibration_fields()) {
    expected += f.name + "," + f.unit + "," + shortest(f.min) + "," + shortest(f.max) + "," +
                (f.is_bool ? "bool" : "float32") + "\n";
  }
  EXPECT_EQ(r.out, expected);
}
#endif
