// amtcal-sil end to end: the trace it writes gives the same criteria in amtcal-calib evaluate.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "scratch_dir.hpp"
#include "run_command.hpp"

namespace {

using Result = amtcal::test::CliResult;

/// stdout only (stderr dropped): the JSON is parsed.
Result run(const std::string& cmd) { return amtcal::test::run_command(cmd, amtcal::test::Stderr::Discard); }

/// A file in this process's scratch directory (removed at exit).
std::string temp_path(const std::string& name) {
  static const amtcal::test::ScratchDir scratch("sil_cli");
  return (scratch / name).string();
}

}  // namespace

TEST(SilCli, TraceEvaluatesToTheSameCriteriaInAmtcalCalib) {
  const std::string trace = temp_path("default.csv");
  const Result sil = run(std::string(AMTCAL_SIL_EXE) + " --json --noise --seed 3 --out " + trace);
  ASSERT_EQ(sil.exit_code, 0) << sil.out;
  const Result eval = run(std::string(AMTCAL_CALIB_EXE) + " evaluate --json " + trace);
  ASSERT_EQ(eval.exit_code, 0) << eval.out;
  const nlohmann::json a = nlohmann::json::parse(sil.out);
  const nlohmann::json b = nlohmann::json::parse(eval.out);
  EXPECT_EQ(a, b);
  for (const char* key : {"t1_ms", "t2_ms", "t3_ms", "tsyn_ms", "D_m_s3", "jpos_m_s3", "apos_m_s2", "jneg_m_s3",
                          "wear_J", "e_nrms_pct", "shift_ok"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_TRUE(a["shift_ok"].get<bool>());
}

TEST(SilCli, FailedShiftExitsOneBadScenarioExitsTwo) {
  const std::string trace = temp_path("fail.csv");
  // A 1 ms post-synchronization with no tail: the run ends before the sleeve can be in gear.
  const std::string scenario = temp_path("cut.toml");
  {
    std::FILE* f = std::fopen(scenario.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("[scenario]\nname = \"cut\"\nkind = \"synchronizer-shift\"\n[shift]\nt3_ms = 1\ntail_ms = 0\n", f);
    std::fclose(f);
  }
  EXPECT_EQ(run(std::string(AMTCAL_SIL_EXE) + " --scenario " + scenario + " --out " + trace).exit_code, 1);
  EXPECT_TRUE(std::filesystem::exists(trace));  // the trace explains the failure
  EXPECT_EQ(run(std::string(AMTCAL_SIL_EXE) + " --scenario /nonexistent/x.toml --out " + trace).exit_code, 2);
}

TEST(SilCli, SweepWritesOneTracePerPointAndPrintsOneJsonObjectEach) {
  const std::string out = temp_path("sweep.csv");
  const Result sil = run(std::string(AMTCAL_SIL_EXE) + " --json --scenario " + AMTCAL_SCENARIO_DIR +
                         "/sweep_t3_fig3_26.toml --out " + out);
  ASSERT_EQ(sil.exit_code, 0) << sil.out;
  std::istringstream lines(sil.out);
  std::string line;
  int objects = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    EXPECT_TRUE(nlohmann::json::parse(line)["shift_ok"].get<bool>()) << line;
    ++objects;
  }
  EXPECT_EQ(objects, 5);
  for (const char* v : {"80", "118", "157", "195", "233"}) {
    const std::filesystem::path p =
        std::filesystem::path(out).replace_filename(std::filesystem::path(out).stem().string() + "_t3_ms" + v + ".csv");
    EXPECT_TRUE(std::filesystem::exists(p)) << p;
  }
}

TEST(SilCli, CompareListsEveryControllerOnTheDefaultShiftAndTheSweeps) {
  const Result r = run(std::string(AMTCAL_SIL_EXE) + " --compare");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* c : {"asmc ", "asmc-nofuzzy", "asmc-nosmpc", "pi "}) {
    EXPECT_NE(r.out.find(std::string(c)), std::string::npos) << c;
  }
  EXPECT_NE(r.out.find("t3 sweep 233 ms"), std::string::npos);
  EXPECT_NE(r.out.find("t2 sweep 80 ms"), std::string::npos);
  EXPECT_NE(r.out.find("e_NRMS"), std::string::npos);
}
