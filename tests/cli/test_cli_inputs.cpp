// Bad input at each executable's command line, end to end: every case exits 2 with one line on
// stderr that names the option or the file (and line, and key), and nothing is written.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "run_command.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using amtcal::test::CliResult;
using amtcal::test::run_command;

const amtcal::test::ScratchDir& scratch() {
  static const amtcal::test::ScratchDir dir("cli_inputs");
  return dir;
}

fs::path file_with(const std::string& name, const std::string& content) {
  const fs::path p = scratch() / name;
  amtcal::calib::write_file_atomically(p, content);
  return p;
}

/// Exit 2 and exactly one line of output (stdout and stderr together) containing every part.
void expect_bad_input(const CliResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  for (const std::string& p : parts) EXPECT_NE(r.out.find(p), std::string::npos) << "'" << p << "' in: " << r.out;
}

CliResult sil(const std::string& args) { return run_command(std::string(AMTCAL_SIL_EXE) + " " + args); }
CliResult calib(const std::string& args) { return run_command(std::string(AMTCAL_CALIB_EXE) + " " + args); }
CliResult lcm2csv(const std::string& args) { return run_command(std::string(AMTCAL_LCM2CSV_EXE) + " " + args); }

// Three samples, sleeve in neutral throughout: a valid trace whose shift fails (exit 1).
const char* kNeutralTrace =
    "time_s,gear_position_mm,sync_speed_difference_rad_s,seat_accel_m_s2\n0,20,-70,0\n0.001,20,-70,0\n"
    "0.002,20,-70,0\n";

TEST(CliInputs, SilRejectsANegativeSeedANanDurationAndABadOutputBeforeSimulating) {
  const fs::path out = scratch() / "sil.csv";
  expect_bad_input(sil("--seed -1 --noise --out " + out.string()),
                   {"amtcal-sil: --seed: '-1' is not a non-negative integer"});
  expect_bad_input(sil("--seed 9223372036854775808 --out " + out.string()), {"--seed: ", "out of range"});
  expect_bad_input(sil("--t1 nan --out " + out.string()), {"amtcal-sil: --t1: 'nan' is not a finite number"});
  expect_bad_input(sil("--t2 0.5 --out " + out.string()), {"--t2: 0.5 is out of range (allowed 1 .. 2000)"});
  expect_bad_input(sil("--out /nonexistent/dir/sil.csv"),
                   {"--out: /nonexistent/dir/sil.csv: directory /nonexistent/dir does not exist"});
  expect_bad_input(sil("--out " + scratch().path().string()),
                   {"--out: " + scratch().path().string() + ": is a directory"});
  expect_bad_input(sil("--scenario " + scratch().path().string() + " --out " + out.string()),
                   {"--scenario: " + scratch().path().string() + ": is a directory"});
  expect_bad_input(sil("--calibration " + (scratch() / "none.csv").string() + " --out " + out.string()),
                   {"--calibration: ", "none.csv: cannot read: No such file or directory"});
  expect_bad_input(sil(""), {"amtcal-sil: --out TRACE.csv (unless --compare) is required"});
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliInputs, EvaluateRejectsNonFiniteAndNonPositiveSettingsAsUsageErrors) {
  const fs::path trace = file_with("neutral.csv", kNeutralTrace);
  EXPECT_EQ(calib("evaluate " + trace.string()).exit_code, 1);  // valid input, the shift fails
  expect_bad_input(calib("evaluate " + trace.string() + " --neutral-mm nan"),
                   {"amtcal-calib evaluate: --neutral-mm: 'nan' is not a finite number"});
  expect_bad_input(calib("evaluate " + trace.string() + " --end-mm inf"), {"--end-mm: 'inf' is not a finite number"});
  expect_bad_input(calib("evaluate " + trace.string() + " --synchronized-rad-s -1"),
                   {"--synchronized-rad-s: -1 must be positive"});
  expect_bad_input(calib("evaluate " + trace.string() + " --max-dw-at-engagement-rad-s 0"),
                   {"--max-dw-at-engagement-rad-s: 0 must be positive"});
  expect_bad_input(calib("evaluate " + scratch().path().string()), {scratch().path().string() + ": is a directory"});
}

TEST(CliInputs, ATraceMetadataKeyGivenTwiceIsAnErrorNamingBothLines) {
  const std::string text = std::string("# end_position_mm=27\n# end_position_mm=30\n") + kNeutralTrace;
  try {
    amtcal::calib::parse_trace_csv(text, "t.csv");
    ADD_FAILURE() << "the second end_position_mm was accepted";
  } catch (const amtcal::calib::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "t.csv:2: end_position_mm: duplicate metadata key (first on line 1)");
  }
  const fs::path trace = file_with("twice.csv", text);
  expect_bad_input(calib("evaluate " + trace.string()),
                   {trace.string() + ":2: end_position_mm: duplicate metadata key (first on line 1)"});
  const fs::path negative = file_with("negative.csv", std::string("# end_tolerance_mm=-0.2\n") + kNeutralTrace);
  expect_bad_input(calib("evaluate " + negative.string()),
                   {negative.string() + ":1: end_tolerance_mm: must be positive"});
}

TEST(CliInputs, CampaignCreatedMustBeAnIso8601DateOrDateTime) {
  const std::string config = std::string(AMTCAL_SOURCE_DIR) + "/configs/campaign_default.toml";
  const fs::path out = scratch() / "campaign";
  for (const char* bad : {"yesterday", "'2026-01-01\n# source=injected'", "2026-02-30"}) {
    expect_bad_input(calib("campaign --config " + config + " --out " + out.string() + " --created " + bad),
                     {"amtcal-calib campaign: --created: ", "is not an ISO 8601 date or date-time"});
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliInputs, JobsNameAnUnusableConfigOutputOrCheckpoint) {
  const fs::path regular = file_with("regular.txt", "x\n");
  const fs::path config =
      file_with("opt.toml", "[optimize]\nalgorithm = \"mlia-gp-hm\"\nseed = 7\npopulation = 10\ngenerations = 2\n");
  expect_bad_input(calib("optimize --config " + scratch().path().string() + " --out " + (scratch() / "o").string()),
                   {"--config: " + scratch().path().string() + ": is a directory"});
  expect_bad_input(calib("compare --config " + config.string() + " --out " + regular.string() + "/sub"),
                   {"--out: " + regular.string() + "/sub: " + regular.string() + " is not a directory"});
  expect_bad_input(calib("tune --config " + config.string() + " --out " + regular.string()),
                   {"--out: " + regular.string() + ": exists and is not a directory"});
  const fs::path out = scratch() / "resume";
  fs::create_directories(out / "checkpoint.json");
  expect_bad_input(calib("optimize --resume --config " + config.string() + " --out " + out.string()),
                   {"amtcal-calib: " + (out / "checkpoint.json").string() + ": is a directory"});
}

// --- LCM logs: the 28-byte big-endian event header of lcm-logger, written by hand --------------

void put_be(std::string& s, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFFU));
}

std::string event(std::uint32_t sync, const std::string& channel, std::uint32_t channel_len, std::uint32_t data_len,
                  const std::string& data) {
  std::string s;
  put_be(s, sync, 4);
  put_be(s, 0, 8);        // event number
  put_be(s, 1000000, 8);  // timestamp, us
  put_be(s, channel_len, 4);
  put_be(s, data_len, 4);
  return s + channel + data;
}

constexpr std::uint32_t kSync = 0xEDA1DA01U;

TEST(CliInputs, Lcm2csvChecksEveryEventHeaderAgainstTheFileBeforeDecoding) {
  const std::string plant = "AMTCAL_PLANT_STATE";
  const std::string other = event(kSync, "OTHER", 5, 4, "abcd");  // 28 + 5 + 4 = 37 bytes
  const fs::path out = scratch() / "log.csv";
  struct Case {
    const char* name;
    std::string bytes;
    std::string reason;
  };
  const std::vector<Case> cases{
      {"huge.lcmlog", event(kSync, plant, 18, 0x7FFFFFF0U, "0123456789"),
       "event 1 at byte 0: header claims 18 bytes of channel and 2147483632 bytes of data, the file holds 28 more "
       "(truncated or damaged)"},
      {"negative.lcmlog", other + event(kSync, plant, 18, 0xFFFFFFFFU, ""),
       "event 2 at byte 37: header claims 18 bytes of channel and -1 bytes of data, the file holds 18 more"},
      {"channel.lcmlog", event(kSync, "", 0, 0, ""), "event 1 at byte 0: channel length 0 outside 1 .. 63"},
      {"sync.lcmlog", other + event(0x12345678U, plant, 18, 0, ""),
       "event 2 at byte 37: no LCM log sync word 0xEDA1DA01 (not an LCM log, or damaged)"},
      {"short.lcmlog", other + std::string(10, '\0'),
       "event 2 at byte 37: 10 bytes left, less than an event header (28)"},
      {"others.lcmlog", other + other, "0 usable plant_state samples (need at least 3)"},
  };
  for (const Case& c : cases) {
    const fs::path log = file_with(c.name, c.bytes);
    expect_bad_input(lcm2csv(log.string() + " --out " + out.string()),
                     {"amtcal-lcm2csv: " + log.string() + ": " + c.reason});
  }
  expect_bad_input(lcm2csv(scratch().path().string() + " --out " + out.string()),
                   {"amtcal-lcm2csv: log: " + scratch().path().string() + ": is a directory"});
  EXPECT_FALSE(fs::exists(out));
}

#ifdef AMTCAL_SIL_SOLVER_PROFILE_EXE
TEST(CliInputs, SolverProfileRejectsABadCalibrationFileWithItsLine) {
  const fs::path bad = file_with("bad_cal.csv", "not a calibration\n");
  const CliResult r =
      run_command(std::string(AMTCAL_SIL_SOLVER_PROFILE_EXE) + " --quiet --calibration " + bad.string());
  expect_bad_input(r, {"amtcal-sil-solver-profile: " + bad.string() + ":1:"});
}
#endif

}  // namespace
