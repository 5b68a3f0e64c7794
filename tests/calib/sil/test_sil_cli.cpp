// amtcal-sil end to end: the trace it writes gives the same criteria in amtcal-calib evaluate.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "run_command.hpp"
#include "scratch_dir.hpp"

namespace {

using Result = amtcal::test::CliResult;

/// stdout only (stderr dropped): the JSON is parsed.
Result run(const std::string& cmd) { return amtcal::test::run_command(cmd, amtcal::test::Stderr::Discard); }

/// A file in this process's scratch directory (removed at exit).
std::string temp_path(const std::string& name) {
  static const amtcal::test::ScratchDir scratch("sil_cli");
  return (scratch / name).string();
}

struct SilAndEvaluate {
  nlohmann::json sil, evaluate;  ///< the JSON criteria each printed
};

/// `amtcal-sil ARGS --json --out TRACE`, then `amtcal-calib evaluate ARGS --json TRACE`; nullopt
/// (with the failure recorded) when either does not exit 0.
std::optional<SilAndEvaluate> sil_then_evaluate(const std::string& trace, const std::string& sil_args,
                                                const std::string& evaluate_args) {
  const Result sil = run(std::string(AMTCAL_SIL_EXE) + " --json " + sil_args + " --out " + trace);
  if (sil.exit_code != 0) {
    ADD_FAILURE() << "amtcal-sil exit " << sil.exit_code << ": " << sil.out;
    return std::nullopt;
  }
  const Result eval = run(std::string(AMTCAL_CALIB_EXE) + " evaluate --json " + evaluate_args + " " + trace);
  if (eval.exit_code != 0) {
    ADD_FAILURE() << "amtcal-calib evaluate exit " << eval.exit_code << ": " << eval.out;
    return std::nullopt;
  }
  return SilAndEvaluate{nlohmann::json::parse(sil.out), nlohmann::json::parse(eval.out)};
}

}  // namespace

TEST(SilCli, TraceEvaluatesToTheSameCriteriaInAmtcalCalib) {
  const auto r = sil_then_evaluate(temp_path("default.csv"), "--noise --seed 3", "");
  ASSERT_TRUE(r);
  const nlohmann::json& a = r->sil;
  EXPECT_EQ(a, r->evaluate);
  for (const char* key : {"t1_ms", "t2_ms", "t3_ms", "tsyn_ms", "D_m_s3", "jpos_m_s3", "apos_m_s2", "jneg_m_s3",
                          "wear_J", "e_nrms_pct", "shift_ok"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_TRUE(a["shift_ok"].get<bool>());
}

TEST(SilCli, OutputSpeedAccelerationEvaluatesTheSameInAmtcalCalib) {
  // The trace carries output_shaft_speed_rpm and the plant's r_wheel / i_final in its header,
  // so amtcal-calib derives the same acceleration from the file as amtcal-sil did in memory.
  const std::string trace = temp_path("output_speed.csv");
  const auto r = sil_then_evaluate(trace, "--acceleration output-speed", "--acceleration output-speed");
  ASSERT_TRUE(r);
  const nlohmann::json& a = r->sil;
  EXPECT_EQ(a, r->evaluate);
  EXPECT_EQ(a["acceleration_source"], "output_speed");
  // The seat scoring of the same file is another signal: other comfort figures, same phases.
  const nlohmann::json seat =
      nlohmann::json::parse(run(std::string(AMTCAL_CALIB_EXE) + " evaluate --json " + trace).out);
  EXPECT_EQ(seat["acceleration_source"], "seat");
  EXPECT_EQ(seat["tsyn_ms"], a["tsyn_ms"]);
  EXPECT_NE(seat["D_m_s3"], a["D_m_s3"]);
}

TEST(SilCli, FailedShiftExitsOneBadScenarioExitsTwo) {
  const std::string trace = temp_path("fail.csv");
  // A 1 ms synchronization and post-synchronization with no tail: the run ends 94 ms after the
  // trigger, long before the ring has synchronized and let the sleeve into the gear.
  const std::string scenario = temp_path("cut.toml");
  {
    std::FILE* f = std::fopen(scenario.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(
        "[scenario]\nname = \"cut\"\nkind = \"synchronizer-shift\"\n[shift]\nt2_ms = 1\nt3_ms = 1\ntail_ms = 0\n", f);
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
