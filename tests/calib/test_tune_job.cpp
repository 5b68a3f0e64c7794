// `amtcal-calib tune` end to end: bad configs fail with file:line[:column]: field: reason, exit 2
// and leave the output directory untouched; a small job replaces it as a whole with a readable
// calibration, the fitness history per stage and generation, and the config used.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/jobs/tune_job.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "run_command.hpp"
#include "scratch_dir.hpp"
#include "text_file.hpp"

namespace fs = std::filesystem;
using namespace amtcal;

namespace {

using amtcal::test::read_text;

using amtcal::test::CliResult;
CliResult run_cli(const std::string& args, const std::string& exe = AMTCAL_CALIB_EXE) {
  return amtcal::test::run_command(exe + " " + args);
}

/// This process's scratch directory (removed at exit).
const fs::path& scratch() {
  static const test::ScratchDir dir("tune_job");
  return dir.path();
}

/// A valid one-stage config; `stage_extra` lands in [[tune.stage]], `ga` in [tune.stage.ga].
std::string config(const std::string& tune_extra = "", const std::string& stage_extra = "",
                   const std::string& ga = "population = 4\ngenerations = 1\n") {
  return "[tune]\nseed = 2\nthreads = 2\ncompare = false\n" + tune_extra +
         "\n[[tune.stage]]\nname = \"fsmpc\"\nkind = \"parameters\"\n"
         "parameters = [\"asmc.fsmpc.c1_per_s\", \"asmc.fsmpc.law.w_pm_s\"]\nsmpc = false\nfuzzy = false\n"
         "t1_ms = [92]\nt2_ms = [182]\nt3_ms = [84]\n" +
         stage_extra + "[tune.stage.ga]\n" + ga;
}

/// The message reading the config gives (the library path the CLI uses).
std::string read_error(const std::string& text) {
  try {
    calib::ConfigFile f = calib::ConfigFile::parse(text, "tune.toml");
    calib::jobs::read_tune_settings(f);
  } catch (const calib::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

/// An existing output directory with a marker, to see that a failed job leaves it alone.
fs::path prepared_out(const std::string& name) {
  const fs::path out = scratch() / name;
  fs::create_directories(out);
  calib::write_file_atomically(out / "marker.txt", "previous result\n");
  return out;
}

void expect_untouched(const fs::path& out) {
  EXPECT_EQ(read_text(out / "marker.txt"), "previous result\n");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(out)) entries += e.path().filename() == "marker.txt" ? 1U : 100U;
  EXPECT_EQ(entries, 1U) << "files appeared in " << out;
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "temp dir left: " << e.path();
  }
}

}  // namespace

TEST(TuneJob, ConfigErrorsNameFileLineFieldAndReason) {
  struct Case {
    std::string label, text, expected;
  };
  const std::vector<Case> cases{
      {"empty file", "", "tune.toml: empty file"},
      {"unknown key (typo)", config("seeed = 3\n"), "tune.toml:5:1: tune.seeed: unknown key"},
      {"missing required key", config("", "", "population = 4\n").replace(config().find("smpc = false\n"), 13, ""),
       "tune.stage[0].smpc: required key missing"},
      {"wrong type", config("noise = 3\n"), "tune.toml:5:9: tune.noise: "},
      {"out of range", config("", "", "population = 1\ngenerations = 1\n"),
       "tune.stage[0].ga.population: 1 is out of range (allowed 2 .. 100000)"},
      {"probability out of range", config("", "", "population = 4\ngenerations = 1\nmutation_probability = 1.5\n"),
       "tune.stage[0].ga.mutation_probability: 1.5 is out of range"},
      {"nan", config("", "", "population = 4\ngenerations = 1\ncrossover_probability = nan\n"),
       "tune.toml:18:25: tune.stage[0].ga.crossover_probability: must be a finite number"},
      {"inf", config("", "", "population = 4\ngenerations = 1\ncrossover_probability = inf\n"),
       "tune.toml:18:25: tune.stage[0].ga.crossover_probability: must be a finite number"},
      {"decimal comma", config("", "", "population = 4\ngenerations = 1\ncrossover_probability = 0,95\n"),
       "tune.toml:18:26:"},
      {"hexadecimal", config("", "", "population = 0x10\ngenerations = 1\n"), "tune.stage[0].ga.population:"},
      {"unit glued to the number", config("tail_ms = 60ms\n"), "tune.toml:5:"},
      {"negative valve-effort weight", config("effort_weight_pct_per_A_s = -0.005\n"),
       "tune.toml:5:29: tune.effort_weight_pct_per_A_s: -0.005 is out of range"},
      {"unknown parameter", config("", "").replace(config().find("asmc.fsmpc.c1_per_s"), 19, "asmc.fsmpc.c3_per_s"),
       "tune.stage[0].parameters"},
      {"inconsistent case lists", config().replace(config().find("t2_ms = [182]"), 13, "t2_ms = [182, 100]"),
       "tune.stage[0].t2_ms: has 2 values, t1_ms has 1 (one per case)"},
      {"range lower bound above upper",
       config("", "[[tune.stage.range]]\nparameter = \"asmc.fsmpc.c1_per_s\"\nmin = 300\nmax = 100\n"),
       "tune.stage[0].range[0].min: 300 is not below max 100 (inconsistent range)"},
      {"duration out of range", config().replace(config().find("t1_ms = [92]"), 12, "t1_ms = [0]"),
       "tune.stage[0].t1_ms"},
  };
  for (const Case& c : cases) {
    const std::string msg = read_error(c.text);
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.label << ": got '" << msg << "'";
    EXPECT_EQ(msg.rfind("tune.toml", 0), 0U) << c.label << ": " << msg;
  }
  // Duplicate key: a TOML error with its line.
  EXPECT_NE(read_error(config("seed = 4\n")).find("tune.toml:5:"), std::string::npos)
      << read_error(config("seed = 4\n"));
}

TEST(TuneJob, BadConfigsExitTwoAndLeaveTheOutputUntouched) {
  const fs::path out = prepared_out("bad");
  const std::vector<std::pair<std::string, std::string>> cfgs{
      {"typo.toml", config("seeed = 3\n")},
      {"range.toml", config("", "", "population = 1\ngenerations = 1\n")},
      {"empty.toml", ""},
  };
  for (const auto& [name, text] : cfgs) {
    const fs::path cfg = scratch() / name;
    calib::write_file_atomically(cfg, text);
    const CliResult r = run_cli("tune --config " + cfg.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find(cfg.string() + ":"), std::string::npos) << r.out;
    expect_untouched(out);
  }
  const CliResult missing =
      run_cli("tune --config " + (scratch() / "missing.toml").string() + " --out " + out.string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("missing.toml: cannot read: No such file or directory"), std::string::npos) << missing.out;
  expect_untouched(out);
}

TEST(TuneJob, SmallJobReplacesTheOutputDirectoryAsAWhole) {
  const fs::path out = prepared_out("good");
  // Outputs of an earlier tune run: replaced by the new set, not merged with it.
  calib::write_file_atomically(out / "history.csv", "stale\n");
  fs::create_directories(out / "failures");
  calib::write_file_atomically(out / "failures/old.csv", "stale\n");
  const fs::path cfg = scratch() / "small.toml";
  calib::write_file_atomically(cfg, config("", "", "population = 4\ngenerations = 2\n"));
  const CliResult r = run_cli("tune --config " + cfg.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("tune: stage 1/1 fsmpc"), std::string::npos) << r.out;  // progress
  EXPECT_NE(r.out.find("eval/s"), std::string::npos);
  EXPECT_NE(read_text(out / "history.csv"), "stale\n");
  EXPECT_FALSE(fs::exists(out / "failures/old.csv"));
  EXPECT_EQ(read_text(out / "marker.txt"), "previous result\n");  // not a tune output: carried over
  const calib::ActuatorCalibrationFile cal = calib::read_actuator_calibration_csv(out / "calibration.csv");
  EXPECT_TRUE(tcu::actuator_calibration_valid(cal.calibration));
  // Flags come from the start calibration, not from the stage's scoring switches.
  EXPECT_TRUE(cal.calibration.asmc.smpc_enabled);
  EXPECT_TRUE(cal.calibration.asmc.fuzzy_enabled);
  // history: header + generations 0..2 of the one stage, max fitness never falls (truncation).
  std::istringstream h(read_text(out / "history.csv"));
  std::string line;
  std::getline(h, line);
  EXPECT_EQ(line, "stage,generation,max_fitness,mean_fitness,best_e_nrms,evaluations");
  double last_max = 0.0;
  int rows = 0;
  while (std::getline(h, line)) {
    const std::size_t a = line.find(',', line.find(',') + 1), b = line.find(',', a + 1);
    const double max_f = std::stod(line.substr(a + 1, b - a - 1));
    EXPECT_GE(max_f, last_max);
    last_max = max_f;
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  EXPECT_NE(read_text(out / "config.toml").find("# amtcal-calib tune: GA seeds used: fsmpc=2"), std::string::npos);
  EXPECT_NE(read_text(out / "summary.txt").find("fsmpc"), std::string::npos);
  for (const auto& e : fs::directory_iterator(scratch())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(TuneJob, ShippedConfigsAreValid) {
  for (const char* name : {"tune_thesis.toml", "tune_small.toml"}) {
    calib::ConfigFile f = calib::ConfigFile::load(fs::path(AMTCAL_SOURCE_DIR) / "configs" / name);
    const calib::jobs::TuneSettings s = calib::jobs::read_tune_settings(f);
    ASSERT_GE(s.stages.size(), 3U) << name;
    EXPECT_FALSE(s.stages[0].fuzzy_rules);
    EXPECT_TRUE(s.stages[2].fuzzy_rules);
  }
  // The thesis config: the three ASMC stages, the PI baseline's stage and the engagement checks
  // in the other seven neighbouring shifts.
  calib::ConfigFile f = calib::ConfigFile::load(fs::path(AMTCAL_SOURCE_DIR) / "configs" / "tune_thesis.toml");
  const calib::jobs::TuneSettings s = calib::jobs::read_tune_settings(f);
  ASSERT_EQ(s.stages.size(), 4U);
  EXPECT_TRUE(s.stages[3].pi);
  EXPECT_EQ(s.engagement_checks.size(), 7U);
  // Table 3.2: populations 60 / 60 / 200, generations 30 / 22 / 30, p_c 0.95, p_m 0.5.
  EXPECT_EQ(s.stages[0].ga.population_size, 60U);
  EXPECT_EQ(s.stages[1].ga.max_generations, 22U);
  EXPECT_EQ(s.stages[2].ga.population_size, 200U);
  EXPECT_EQ(s.stages[2].ga.max_generations, 30U);
  for (const auto& st : s.stages) {
    EXPECT_EQ(st.ga.crossover_probability, 0.95);
    EXPECT_EQ(st.ga.mutation_probability, 0.5);
  }
  EXPECT_EQ(s.stages[0].parameters.size(), 8U);  // SMSC + the SMC of FSMPC: c1, c2, lambda, W each
  EXPECT_FALSE(s.stages[0].smpc);
  EXPECT_FALSE(s.stages[0].fuzzy);
  EXPECT_TRUE(s.stages[1].smpc);
  EXPECT_FALSE(s.stages[1].fuzzy);
  EXPECT_EQ(s.effort_weight_pct_per_A_s, 0.005);  // the shipped default was tuned with it (docs/TUNING.md)
  calib::ConfigFile small = calib::ConfigFile::load(fs::path(AMTCAL_SOURCE_DIR) / "configs" / "tune_small.toml");
  EXPECT_EQ(calib::jobs::read_tune_settings(small).effort_weight_pct_per_A_s, 0.0);  // the thesis's objective
}

TEST(TuneJob, AmtcalSilRunsWithACalibrationFile) {
  // amtcal-sil --calibration FILE runs the shift with that file's calibration: the hand-tuned
  // file gives the library's e_NRMS for the hand-tuned calibration, not the compiled default's.
  const fs::path file = fs::path(AMTCAL_SOURCE_DIR) / "tcu" / "calibration" / "actuator_hand_tuned.csv";
  const fs::path trace = scratch() / "sil_trace.csv";
  const CliResult r = run_cli("--json --calibration " + file.string() + " --out " + trace.string(), AMTCAL_SIL_EXE);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string& out = r.out;
  const std::size_t at = out.find("\"e_nrms_pct\":");
  ASSERT_NE(at, std::string::npos) << out;
  const double cli = std::stod(out.substr(at + 13));
  calib::SyncShiftBench bench(plant::lupo_amt_parameters(), calib::SyncBenchSetup{});
  calib::SyncShiftRun run;
  run.calibration = calib::read_actuator_calibration_csv(file).calibration;
  const double hand = bench.run(run).criteria.e_nrms_pct.value_or(-1.0);
  run.calibration.reset();
  const double compiled = bench.run(run).criteria.e_nrms_pct.value_or(-1.0);
  EXPECT_NEAR(cli, hand, 1e-6 * hand);
  EXPECT_GT(std::abs(hand - compiled), 0.1) << "the file must make a difference";
}

TEST(TuneJob, FailedEvaluationsAreSavedAsCalibrationFilesThatReadBackExactly) {
  // Each failed evaluation's calibration goes to failures/<stage>_<evaluation>.csv and is listed
  // in failures.csv with its cause, so the failure can be replayed with amtcal-sil --calibration.
  calib::jobs::TuneOutcome outcome;
  outcome.tuned = tcu::hand_tuned_actuator_calibration();
  calib::jobs::TuneStageResult stage;
  stage.name = "smsc-fsmpc";
  tcu::ActuatorCalibration failed = tcu::hand_tuned_actuator_calibration();
  failed.asmc.fsmpc.law.lambda_pm *= 3.0F;
  failed.asmc.smpc_enabled = false;  // as evaluated: the stage's switches
  const std::string cause =
      "case 92/182/84 ms: plant failed at t = 0.229750 s in mode logic: more than 200 \"mode\" changes";
  stage.failures.push_back(calib::jobs::TuneFailure{117, cause, failed});
  outcome.stages.push_back(stage);
  const fs::path out = scratch() / "with_failures";
  calib::jobs::write_tune_outputs(out, outcome, "# config\n", "cfg.toml");
  EXPECT_EQ(read_text(out / "failures.csv"),
            "stage,evaluation,calibration_file,cause\n"
            "smsc-fsmpc,117,failures/smsc-fsmpc_000117.csv,\"case 92/182/84 ms: plant failed at t = 0.229750 s in mode "
            "logic: more than 200 'mode' changes\"\n");
  const calib::ActuatorCalibrationFile back =
      calib::read_actuator_calibration_csv(out / "failures/smsc-fsmpc_000117.csv");
  EXPECT_TRUE(calib::same_calibration(back.calibration, failed));
  EXPECT_FALSE(calib::same_calibration(back.calibration, outcome.tuned));
  EXPECT_EQ(back.metadata.name, "failed_smsc-fsmpc_000117");

  // No failure, no failures.csv and no failures/ directory.
  outcome.stages[0].failures.clear();
  calib::jobs::write_tune_outputs(out, outcome, "# config\n", "cfg.toml");
  EXPECT_FALSE(fs::exists(out / "failures.csv"));
  EXPECT_FALSE(fs::exists(out / "failures"));
  EXPECT_TRUE(fs::exists(out / "calibration.csv"));
}
