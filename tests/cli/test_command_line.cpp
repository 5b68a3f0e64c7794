// The shared command line (calib/cli/command_line.hpp) and the input-file rule
// (calib/formats/input_file.hpp): each validator against values worked out by hand, the main
// wrapper's exit codes and its one-line messages.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/jobs/stop_request.hpp"
#include "scratch_dir.hpp"

namespace {

namespace cli = amtcal::calib::cli;
namespace fs = std::filesystem;

/// The validator's verdict on text: "" accepted, else the reason.
std::string verdict(const CLI::Validator& v, std::string text) { return v(text); }

TEST(CommandLineValidators, FiniteRejectsNanInfAndTrailingText) {
  for (const char* ok : {"0", "-3", "1.5", "1e3", "+2"}) EXPECT_EQ(verdict(cli::finite(), ok), "") << ok;
  EXPECT_EQ(verdict(cli::finite(), "nan"), "'nan' is not a finite number");
  EXPECT_EQ(verdict(cli::finite(), "-inf"), "'-inf' is not a finite number");
  EXPECT_EQ(verdict(cli::finite(), "12ms"), "trailing characters 'ms' after 12");
  EXPECT_NE(verdict(cli::finite(), ""), "");
}

TEST(CommandLineValidators, FiniteRangeIncludesItsEndsAndRejectsNan) {
  const CLI::Validator v = cli::finite_range(1.0, 2000.0);
  EXPECT_EQ(verdict(v, "1"), "");
  EXPECT_EQ(verdict(v, "2000"), "");
  EXPECT_EQ(verdict(v, "0.999"), "0.999 is out of range (allowed 1 .. 2000)");
  EXPECT_EQ(verdict(v, "2000.5"), "2000.5 is out of range (allowed 1 .. 2000)");
  EXPECT_EQ(verdict(v, "nan"), "'nan' is not a finite number");  // CLI::Range lets nan through
}

TEST(CommandLineValidators, PositiveRejectsZeroAndNegatives) {
  EXPECT_EQ(verdict(cli::positive(), "0.001"), "");
  EXPECT_EQ(verdict(cli::positive(), "0"), "0 must be positive");
  EXPECT_EQ(verdict(cli::positive(), "-1"), "-1 must be positive");
  EXPECT_EQ(verdict(cli::positive(), "inf"), "'inf' is not a finite number");
}

TEST(CommandLineValidators, NonNegativeIntegerRejectsSignsFractionsAndOverflow) {
  const std::uint64_t max = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  const CLI::Validator v = cli::non_negative_integer(max);
  EXPECT_EQ(verdict(v, "0"), "");
  EXPECT_EQ(verdict(v, "9223372036854775807"), "");                   // 2^63 - 1
  EXPECT_EQ(verdict(v, "-1"), "'-1' is not a non-negative integer");  // not 2^64 - 1
  EXPECT_EQ(verdict(v, "+1"), "'+1' is not a non-negative integer");
  EXPECT_EQ(verdict(v, "1.0"), "'1.0' is not a non-negative integer");
  EXPECT_EQ(verdict(v, "9223372036854775808"),
            "9223372036854775808 is out of range (allowed 0 .. 9223372036854775807)");
  EXPECT_EQ(verdict(v, "18446744073709551616"),  // 2^64: does not fit 64 bits at all
            "18446744073709551616 is out of range (allowed 0 .. 9223372036854775807)");
}

TEST(CommandLineValidators, Iso8601AcceptsCalendarDatesAndDateTimesOnly) {
  for (const char* ok : {"2026-01-01", "2026-01-01T00:00:00Z", "2026-12-22T13:45", "2024-02-29T23:59:60.25+05:30",
                         "2026-06-30T08:00:00-02:00", "2000-02-29"}) {
    EXPECT_TRUE(cli::is_iso8601(ok)) << ok;
  }
  for (const char* bad : {"yesterday", "", "2026-01-01\nname=x", "2026-01-01T00:00:00Z\n# source=x", "2025-02-29",
                          "1900-02-29", "2026-13-01", "2026-04-31", "2026-00-10", "2026-1-1", "2026-01-01 00:00:00",
                          "2026-01-01T24:00", "2026-01-01T12:60", "2026-01-01T12:00:61", "2026-01-01T12:00:00.",
                          "2026-01-01T12:00:00+0530", "2026-01-01T12:00:00Zx", "20260101"}) {
    EXPECT_FALSE(cli::is_iso8601(bad)) << bad;
  }
  EXPECT_EQ(verdict(cli::iso8601(), "2026-01-01\nname=x"),
            "'2026-01-01 name=x' is not an ISO 8601 date or date-time (YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ)");
}

TEST(InputFile, ADirectoryAndAMissingFileNameThePath) {
  const amtcal::test::ScratchDir scratch("input_file");
  const fs::path file = scratch / "a.txt";
  amtcal::calib::write_file_atomically(file, "x,y\n1,2\n");
  EXPECT_EQ(amtcal::calib::read_input_file(file), "x,y\n1,2\n");
  EXPECT_EQ(amtcal::calib::input_file_problem(file), "");
  EXPECT_EQ(amtcal::calib::input_file_problem(scratch.path()), "is a directory");
  EXPECT_EQ(amtcal::calib::input_file_problem(scratch / "missing.csv"), "cannot read: No such file or directory");
  try {
    amtcal::calib::read_input_file(scratch.path());
    ADD_FAILURE() << "a directory was read";
  } catch (const amtcal::calib::InputError& e) {
    EXPECT_EQ(std::string(e.what()), scratch.path().string() + ": is a directory");
  }
  EXPECT_EQ(verdict(cli::input_file(), scratch.path().string()), scratch.path().string() + ": is a directory");
  EXPECT_EQ(verdict(cli::input_file(), file.string()), "");
}

TEST(OutputLocations, FileAndDirectoryNeedAWritableExistingDirectory) {
  const amtcal::test::ScratchDir scratch("output_location");
  const std::string dir = scratch.path().string();
  const fs::path file = scratch / "f.csv";
  amtcal::calib::write_file_atomically(file, "x\n");
  EXPECT_EQ(verdict(cli::output_file(), dir + "/new.csv"), "");
  EXPECT_EQ(verdict(cli::output_file(), file.string()), "");  // replaced atomically
  EXPECT_EQ(verdict(cli::output_file(), dir), dir + ": is a directory");
  EXPECT_EQ(verdict(cli::output_file(), dir + "/no/x.csv"), dir + "/no/x.csv: directory " + dir + "/no does not exist");
  EXPECT_EQ(verdict(cli::output_file(), file.string() + "/x.csv"),
            file.string() + "/x.csv: " + file.string() + " is not a directory");

  EXPECT_EQ(verdict(cli::output_directory(), dir), "");
  EXPECT_EQ(verdict(cli::output_directory(), dir + "/a/b/c"), "");  // created by the job
  EXPECT_EQ(verdict(cli::output_directory(), file.string()), file.string() + ": exists and is not a directory");
  EXPECT_EQ(verdict(cli::output_directory(), file.string() + "/sub"),
            file.string() + "/sub: " + file.string() + " is not a directory");
}

/// run_main on an app with one validated option; body's result or exception as given.
struct MainRun {
  int exit_code;
  std::string err;
};
MainRun run_main_with(std::vector<std::string> args, const std::function<int()>& body) {
  CLI::App app{"test program"};
  double x = 0.0;
  app.add_option("--x", x, "a number")->check(cli::finite());
  std::vector<char*> argv;
  std::string program = "/some/dir/amtcal-test";
  argv.push_back(program.data());
  for (std::string& a : args) argv.push_back(a.data());
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  const int code = cli::run_main(app, static_cast<int>(argv.size()), argv.data(), body);
  testing::internal::GetCapturedStdout();
  return {code, testing::internal::GetCapturedStderr()};
}

TEST(RunMain, UsageErrorsExitTwoWithOneLineAndHelpExitsZero) {
  int ran = 0;
  const auto body = [&ran] { return ++ran, 0; };
  MainRun r = run_main_with({"--x", "nan"}, body);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "amtcal-test: --x: 'nan' is not a finite number (--help for usage)\n");
  r = run_main_with({"--y"}, body);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "amtcal-test: The following argument was not expected: --y (--help for usage)\n");
  r = run_main_with({"--help"}, body);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(ran, 0);  // neither a usage error nor --help runs the program
  r = run_main_with({"--x", "2"}, body);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(ran, 1);
}

TEST(RunMain, ExceptionsBecomeTheirExitCodes) {
  MainRun r = run_main_with({}, [] { return cli::kExitRunFailed; });
  EXPECT_EQ(r.exit_code, 1);
  r = run_main_with({}, []() -> int { throw amtcal::calib::InputError("t.csv", 3, 0, "k", "duplicate\nkey"); });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "amtcal-test: t.csv:3: k: duplicate key\n");  // one line, even for a multi-line reason
  r = run_main_with({}, []() -> int { throw std::invalid_argument("NSGA-II: population must be even"); });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "amtcal-test: NSGA-II: population must be even\n");
  r = run_main_with({}, []() -> int { throw std::runtime_error("out.csv: cannot create temporary file"); });
  EXPECT_EQ(r.exit_code, 1);  // the run failed, the input was fine
  EXPECT_EQ(r.err, "amtcal-test: error: out.csv: cannot create temporary file\n");
  r = run_main_with({}, []() -> int { throw 42; });
  EXPECT_EQ(r.exit_code, 1);
  r = run_main_with({}, []() -> int { throw amtcal::calib::jobs::Interrupted(SIGTERM, "stopped after point 3"); });
  EXPECT_EQ(r.exit_code, 143);
  EXPECT_EQ(r.err, "amtcal-test: interrupted by SIGTERM: stopped after point 3\n");
}

}  // namespace
