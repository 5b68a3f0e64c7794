// amtcal-calib optimize: a small MLIA (GP-HM) run on the SiL shift gives a real trade-off
// front; resume after an interruption gives exactly the uninterrupted result; the result does
// not depend on the thread count; bad configs name file:line: field and leave output alone.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/jobs/compare_job.hpp"
#include "amtcal/calib/jobs/optimize_job.hpp"
#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/benchmark_problems.hpp"
#include "amtcal/calib/opt/hypervolume.hpp"
#include "amtcal/calib/opt/moo_evaluation_cache.hpp"
#include "calib_cli_runner.hpp"
#include "output_dir_checks.hpp"
#include "scratch_dir.hpp"
#include "text_file.hpp"

using namespace amtcal::calib;

namespace {

using amtcal::test::read_text;

/// A 5-line job file (the config-error tests count lines after it).
std::string mlia_config(int population, int generations) {
  return "[optimize]\nalgorithm = \"mlia-gp-hm\"\nseed = 7\npopulation = " + std::to_string(population) +
         "\ngenerations = " + std::to_string(generations) + "\n";
}

// Population 12 (nA 2), 3 generations: about 100 SiL shifts per run.
const std::string kSmall = mlia_config(12, 3);

jobs::OptimizeSettings settings_of(const std::string& text, unsigned threads) {
  ConfigFile f = ConfigFile::parse(text, "opt.toml");
  jobs::OptimizeSettings s = jobs::read_optimize_settings(f);
  s.threads = threads;
  return s;
}

std::string config_error(const std::string& text) {
  try {
    (void)settings_of(text, 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "ok";
}

/// A path in this process's scratch directory (removed at exit); not created.
std::filesystem::path fresh_dir(const std::string& name) {
  static const amtcal::test::ScratchDir scratch("opt");
  return scratch / name;
}

using amtcal::test::CliResult;
CliResult run_cli(const std::string& args) { return amtcal::test::run_calib_cli(args); }

// For the tests whose assertion is an identity between two runs (resume, thread count): it
// holds at any size, so they use the smallest runs that exercise it; kSmall's front is for
// the physics. Population 10 is small; the resume needs a second generation to resume
// into (about 75 SiL shifts), the thread count test only batches on 2 threads (about 45).
const std::string kTiny = mlia_config(10, 2);
const std::string kOneGeneration = mlia_config(10, 1);

/// An uninterrupted run on 2 threads, shared by the tests (of one process) that compare
/// against it; computed once per config and process.
struct Reference {
  jobs::OptimizeOutcome outcome;
  std::filesystem::path dir;
};

const Reference& reference_run(const std::string& config) {
  static std::map<std::string, Reference> runs;
  auto it = runs.find(config);
  if (it == runs.end()) {
    Reference ref;
    ref.dir = fresh_dir("reference_" + std::to_string(runs.size()));
    ref.outcome = jobs::run_optimize(settings_of(config, 2), ref.dir, false, {});
    jobs::write_optimize_outputs(ref.dir, ref.outcome, settings_of(config, 2), config);
    it = runs.emplace(config, std::move(ref)).first;
  }
  return it->second;
}

}  // namespace

TEST(OptimizeJob, ConfigErrorsNameFileLineAndField) {
  EXPECT_EQ(config_error(kSmall), "ok");
  EXPECT_EQ(config_error("[optimize]\npopulation = 12\n"), "opt.toml:1: optimize.seed: required key missing");
  EXPECT_NE(
      config_error(std::string(kSmall) + "generatons = 3\n").find("opt.toml:6:1: optimize.generatons: unknown key"),
      std::string::npos);
  EXPECT_NE(config_error(std::string(kSmall) + "algorithm2 = 1\n").find("unknown key"), std::string::npos);
  EXPECT_NE(config_error("[optimize]\nseed = 1\nalgorithm = \"mlia\"\n")
                .find("opt.toml:3:13: optimize.algorithm: 'mlia' is not one of: nsga2"),
            std::string::npos);
  EXPECT_EQ(
      config_error("[optimize]\nseed = 1\ngenerations = 0\n"),
      "opt.toml:3:15: optimize.generations: set generations and/or evaluations (both 0 means the run never ends)");
  EXPECT_EQ(config_error(std::string(kSmall) + "[operating_point]\nfrom_gear = 2\nto_gear = 2\n"),
            "opt.toml:8:11: operating_point.to_gear: must differ from from_gear");
  EXPECT_NE(config_error(std::string(kSmall) + "[controller]\ntype = \"lqr\"\n")
                .find("opt.toml:7:8: controller.type: 'lqr' is not one of: asmc, asmc-nofuzzy, asmc-nosmpc, pi"),
            std::string::npos);
  EXPECT_NE(config_error(std::string(kSmall) + "[operating_point]\ninput_shaft_speed_rpm = -5.0\n")
                .find("opt.toml:7:25: operating_point.input_shaft_speed_rpm: -5 is out of range"),
            std::string::npos);
  // The shipped configs read.
  for (const char* name : {"optimize_thesis.toml", "optimize_small.toml"}) {
    EXPECT_EQ(config_error(read_text(std::filesystem::path(AMTCAL_SOURCE_DIR) / "configs" / name)), "ok") << name;
  }
}

TEST(OptimizeJob, BadConfigOnTheCommandLineExitsTwoAndLeavesOutputUntouched) {
  const auto dir = fresh_dir("badcfg");
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "pareto.csv", "earlier result\n");
  write_file_atomically(dir / "bad.toml", "[optimize]\nseed = 1\npopulation = 3\n");
  const CliResult r = run_cli("optimize --config " + (dir / "bad.toml").string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  // MLIA's nA = population / 5 must be at least 1: the algorithm's own check, at the key.
  EXPECT_NE(r.out.find("bad.toml:3:14: optimize.population: mlia-gp-hm cannot run with population 3 (nD = nC = "
                       "population, nA = population / 5): MLIA setting n_active must be in [1, n_dominant]"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(read_text(dir / "pareto.csv"), "earlier result\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.json"));
  // --resume without a checkpoint is bad input too.
  write_file_atomically(dir / "ok.toml", kSmall);
  const CliResult q = run_cli("optimize --resume --config " + (dir / "ok.toml").string() + " --out " + dir.string());
  EXPECT_EQ(q.exit_code, 2) << q.out;
  EXPECT_NE(q.out.find("checkpoint.json: cannot read: No such file or directory"), std::string::npos) << q.out;
  EXPECT_EQ(read_text(dir / "pareto.csv"), "earlier result\n");
}

TEST(OptimizeJob, SmallShiftRunGivesAFrontOnWhichDFallsAsTsynRises) {
  const Reference& ref = reference_run(kSmall);
  const jobs::OptimizeOutcome& o = ref.outcome;
  ASSERT_FALSE(o.interrupted);
  const std::vector<jobs::ShiftPoint>& p = o.pareto;
  ASSERT_GE(p.size(), 3U);
  for (std::size_t i = 1; i < p.size(); ++i) {
    EXPECT_GT(p[i].tsyn_ms, p[i - 1].tsyn_ms) << i;  // ascending tsyn ...
    EXPECT_LT(p[i].D_m_s3, p[i - 1].D_m_s3) << i;    // ... falling D: a trade-off, no dominated point
  }
  // A real spread: the comfort end synchronizes at least 50 ms later with at least 20 % less D.
  EXPECT_GT(p.back().tsyn_ms - p.front().tsyn_ms, 50.0);
  EXPECT_LT(p.back().D_m_s3, 0.8 * p.front().D_m_s3);
  for (const jobs::ShiftPoint& s : p) {
    // Decision variables in the box on the whole-ms grid; the measured tsyn is at most 12 % longer
    // than the commanded t1 + t2 + t3 and at least t1 + t3 / 2 (t2 is the latest end of the
    // synchronization, which ends earlier once the synchronizer is synchronized); all criteria
    // re-simulated.
    for (double t : {s.t1_ms, s.t2_ms, s.t3_ms}) {
      EXPECT_GE(t, 75.0);
      EXPECT_LE(t, 250.0);
      EXPECT_EQ(t, std::round(t));
    }
    const double commanded_ms = s.t1_ms + s.t2_ms + s.t3_ms;
    EXPECT_LT(s.tsyn_ms, 1.12 * commanded_ms);
    EXPECT_GT(s.tsyn_ms, s.t1_ms + 0.5 * s.t3_ms);
    EXPECT_GT(s.D_m_s3, 0.0);
    EXPECT_GT(s.wear_J, 0.0);
    EXPECT_NE(s.jpos_m_s3, 0.0);
  }
  // The re-simulation reproduces the search's objectives exactly (deterministic SiL).
  ASSERT_EQ(o.result.front.size(), p.size());
  for (const auto& ind : o.result.front) {
    bool found = false;
    for (const jobs::ShiftPoint& s : p) {
      if (s.t1_ms == ind.x[0] && s.t2_ms == ind.x[1] && s.t3_ms == ind.x[2]) {
        found = true;
        EXPECT_EQ(s.D_m_s3, ind.f[0]);
        EXPECT_EQ(s.tsyn_ms, ind.f[1]);
      }
    }
    EXPECT_TRUE(found);
  }
  // Sorted by tsyn: sport is the first point, comfort the last.
  EXPECT_EQ(o.picks.sport, 0U);
  EXPECT_EQ(o.picks.comfort, p.size() - 1);
  // Statistics: every evaluation either simulated or answered from the cache; 3 generations
  // after the initial population, each with local search; history = 4 fronts.
  const jobs::OptimizeStats& st = o.stats;
  EXPECT_EQ(st.generations, 3U);
  EXPECT_EQ(o.result.history.size(), 4U);
  EXPECT_EQ(st.evaluations, st.simulations + st.cache_hits);
  EXPECT_GT(st.local_search_evaluations, 0U);
  EXPECT_EQ(st.final_simulations, p.size());
  // Files: one pareto.csv row per point, picks for the three roles, every generation's front.
  const std::string pareto = read_text(ref.dir / "pareto.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(pareto.begin(), pareto.end(), '\n')), p.size() + 1);
  EXPECT_EQ(pareto.rfind("t1_ms,t2_ms,t3_ms,D_m_s3,tsyn_ms,jpos_m_s3,apos_m_s2,jneg_m_s3,wear_J,pick\n", 0), 0U);
  const std::string picks = read_text(ref.dir / "picks.csv");
  for (const char* role : {"\ncomfort,", "\nmiddle,", "\nsport,"}) EXPECT_NE(picks.find(role), std::string::npos);
  std::size_t history_points = 0;
  for (const auto& g : o.result.history) history_points += g.front.size();
  const std::string gens = read_text(ref.dir / "generations.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(gens.begin(), gens.end(), '\n')), history_points + 1);
  EXPECT_NE(read_text(ref.dir / "run.json").find("\"seed\": 7"), std::string::npos);
  EXPECT_EQ(read_text(ref.dir / "config.toml"), kSmall);
  EXPECT_EQ(read_text(ref.dir / "failures.csv").rfind("t1_ms,t2_ms,t3_ms,cause\n", 0), 0U);
}

TEST(OptimizeJob, ResumeAfterAnInterruptionGivesTheUninterruptedResult) {
  const Reference& ref = reference_run(kTiny);
  const auto dir = fresh_dir("resume");
  jobs::OptimizeHooks stop_after_1;
  stop_after_1.keep_going = [](std::size_t generation) { return generation < 1; };
  const jobs::OptimizeOutcome first = jobs::run_optimize(settings_of(kTiny, 1), dir, false, stop_after_1);
  ASSERT_TRUE(first.interrupted);
  EXPECT_EQ(first.stats.generations, 1U);
  ASSERT_TRUE(std::filesystem::exists(dir / "checkpoint.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "pareto.csv"));
  // Another configuration does not resume this checkpoint.
  try {
    (void)jobs::run_optimize(settings_of(std::string(kTiny) + "[controller]\ntype = \"pi\"\n", 1), dir, true, {});
    ADD_FAILURE() << "resumed a checkpoint of another configuration";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another configuration"), std::string::npos) << e.what();
  }
  // Resume (on another thread count than the reference): the same result.
  const jobs::OptimizeOutcome second = jobs::run_optimize(settings_of(kTiny, 1), dir, true, {});
  ASSERT_FALSE(second.interrupted);
  EXPECT_TRUE(second.stats.resumed);
  EXPECT_EQ(second.stats.resumed_after_generation, 1U);
  jobs::write_optimize_outputs(dir, second, settings_of(kTiny, 1), kTiny);
  EXPECT_EQ(read_text(dir / "pareto.csv"), read_text(ref.dir / "pareto.csv"));
  EXPECT_EQ(read_text(dir / "generations.csv"), read_text(ref.dir / "generations.csv"));
  EXPECT_EQ(second.stats.evaluations, ref.outcome.stats.evaluations);
  EXPECT_EQ(second.stats.local_search_evaluations, ref.outcome.stats.local_search_evaluations);
  // Only what the checkpoint did not hold was simulated: the two parts add up to the
  // uninterrupted run's distinct points.
  EXPECT_EQ(second.stats.checkpoint_entries, first.stats.distinct_points);
  EXPECT_EQ(second.stats.distinct_points, ref.outcome.stats.distinct_points);
  EXPECT_EQ(first.stats.simulations + second.stats.simulations,
            ref.outcome.stats.distinct_points);  // 1 thread: no race
}

TEST(OptimizeJob, ResultDoesNotDependOnTheThreadCount) {
  const Reference& ref = reference_run(kOneGeneration);
  const auto dir = fresh_dir("one_thread");
  const jobs::OptimizeOutcome one = jobs::run_optimize(settings_of(kOneGeneration, 1), dir, false, {});
  EXPECT_EQ(one.stats.threads, 1U);
  EXPECT_EQ(ref.outcome.stats.threads, 2U);
  EXPECT_EQ(jobs::format_pareto_csv(one), jobs::format_pareto_csv(ref.outcome));
  EXPECT_EQ(jobs::format_generations_csv(one.result), jobs::format_generations_csv(ref.outcome.result));
  EXPECT_EQ(one.stats.distinct_points, ref.outcome.stats.distinct_points);
  EXPECT_EQ(one.stats.simulations, one.stats.distinct_points);  // one thread simulates each point once
}

TEST(EvaluationCache, RepeatsAreAnsweredWithoutSimulatingAndResultsAreUnchanged) {
  const opt::BenchmarkProblem bp = opt::make_benchmark("zdt1-3");
  opt::EvaluationCache cache;
  const opt::CachedProblem cached(*bp.problem, cache);
  opt::BatchEvaluator plain(*bp.problem, 1), memo(cached, 2);
  const std::vector<opt::Vector> xs{{0.1, 0.2, 0.3}, {0.5, 0.5, 0.5}, {0.1, 0.2, 0.3}, {0.1, 0.2, 0.30000000000000004}};
  const std::vector<opt::Evaluation> a = plain.evaluate(xs);
  const std::vector<opt::Evaluation> b = memo.evaluate(xs);
  const std::vector<opt::Evaluation> c = memo.evaluate(xs);  // all from the cache now
  for (std::size_t i = 0; i < xs.size(); ++i) {
    EXPECT_EQ(a[i].objectives, b[i].objectives) << i;
    EXPECT_EQ(a[i].objectives, c[i].objectives) << i;
  }
  // Three distinct x (the last differs from the first in the last bit); 8 evaluations.
  EXPECT_EQ(cache.size(), 3U);
  EXPECT_EQ(cache.simulations() + cache.hits(), 8U);
  EXPECT_GE(cache.simulations(), 3U);  // two threads may both simulate a repeat of one batch
  EXPECT_LE(cache.simulations(), 4U);
  EXPECT_EQ(memo.evaluation_count(), 8U);
}

TEST(CompareJob, ShiftProblemAtEqualEvaluationsAndEqualGenerationsAgainstPStar) {
  ConfigFile f = ConfigFile::parse(R"([compare]
problems = ["sil-shift"]
algorithms = ["nsga2", "mlia-gp-hm"]
seeds = [3]
population = 8
mutation = "table-5.1"
equal_evaluations = 40
equal_generations = 1
[operating_point]
input_shaft_speed_rpm = 1660.0
)",
                                   "cmp.toml");
  const jobs::CompareSettings s = jobs::read_compare_settings(f);
  const jobs::CompareOutcome o = jobs::run_compare(s, {});
  ASSERT_EQ(o.records.size(), 4U);  // 2 algorithms x 1 seed x 2 budgets
  for (const jobs::CompareRecord& r : o.records) {
    EXPECT_EQ(r.row.problem, "sil-shift");
    if (r.budget == "evaluations=40") {
      EXPECT_EQ(r.row.evaluations, 40U) << r.row.algorithm;
    } else {
      EXPECT_EQ(r.budget, "generations=1");
      EXPECT_EQ(r.generations, 1U);
    }
    // No analytic front: HV* is P*'s hypervolume, which no single run exceeds; the fronts lie
    // inside the stated reference point, so every run has some hypervolume.
    EXPECT_GT(r.hv_fraction, 0.0) << r.row.algorithm;
    EXPECT_LE(r.hv_fraction, 1.0 + 1e-12) << r.row.algorithm;
    EXPECT_GT(r.row.hypervolume, 0.0);
    // Bounded by the box: D > 0 and tsyn > 0.7 x the shortest commanded 3 x 75 ms (the bound
    // of the optimize test above).
    EXPECT_LT(r.row.hypervolume, 1.2 * (700.0 - 0.7 * 225.0));
    EXPECT_GE(r.row.igd, 0.0);
  }
  // At equal generations MLIA's local search costs more evaluations than NSGA-II's 8 + 8.
  for (const jobs::CompareRecord& r : o.records) {
    if (r.budget != "generations=1") continue;
    if (r.row.algorithm == "NSGA-II") {
      EXPECT_EQ(r.row.evaluations, 16U);
    } else {
      EXPECT_GT(r.row.evaluations, 16U) << r.row.algorithm;
    }
  }
  EXPECT_NE(o.summary.find("sil-shift at equal evaluations (evaluations=40)"), std::string::npos) << o.summary;
  EXPECT_NE(o.summary.find("sil-shift at equal generations (generations=1)"), std::string::npos);
  EXPECT_NE(o.summary.find("reference point (1.2, 700)"), std::string::npos);
  EXPECT_EQ(jobs::kShiftReferencePoint, (opt::Vector{1.2, 700.0}));
}

TEST(OptimizeJob, FailuresCsvListsEachFailedPointWithItsCause) {
  jobs::OptimizeOutcome o;
  o.failed.push_back({{75.0, 80.0, 90.5}, "plant failed: \"mode logic\", 201 changes"});
  EXPECT_EQ(jobs::format_failures_csv(o),
            "t1_ms,t2_ms,t3_ms,cause\n75,80,90.5,\"plant failed: 'mode logic', 201 changes\"\n");
}

TEST(OptimizeJob, CalibrationFileRelativeToTheConfigAndInTheFingerprint) {
  const auto dir = fresh_dir("calibration");
  std::filesystem::create_directories(dir);
  ActuatorCalibrationFile file;
  file.metadata.source = "test";
  file.metadata.created = "2026-12-12T00:00:00Z";
  file.metadata.tool_version = "0";
  file.calibration = amtcal::tcu::hand_tuned_actuator_calibration();
  write_file_atomically(dir / "cal.csv", format_actuator_calibration_csv(file));
  auto read = [&](const std::string& controller_table) {
    write_file_atomically(dir / "opt.toml", std::string(kSmall) + controller_table);
    ConfigFile f = ConfigFile::load(dir / "opt.toml");
    return jobs::read_optimize_settings(f);
  };
  const jobs::OptimizeSettings plain = read("");
  EXPECT_FALSE(plain.shift.run.calibration.has_value());  // the TCU's compiled-in default
  const jobs::OptimizeSettings with_file = read("[controller]\ncalibration = \"cal.csv\"\n");
  ASSERT_TRUE(with_file.shift.run.calibration.has_value());
  EXPECT_TRUE(same_calibration(*with_file.shift.run.calibration, file.calibration));  // used as it is
  EXPECT_EQ(with_file.shift.calibration_file, (dir / "cal.csv").string());
  EXPECT_NE(with_file.fingerprint(), plain.fingerprint());  // a checkpoint does not resume across calibrations
  // With an explicit type the file's controller flags are switched (as amtcal-sil --controller).
  const jobs::OptimizeSettings pi = read("[controller]\ntype = \"asmc-nofuzzy\"\ncalibration = \"cal.csv\"\n");
  ASSERT_TRUE(pi.shift.run.calibration.has_value());
  EXPECT_FALSE(pi.shift.run.calibration->asmc.fuzzy_enabled);
  EXPECT_TRUE(same_calibration(*pi.shift.run.calibration,
                               actuator_calibration_for(SyncController::AsmcNoFuzzy, file.calibration)));
  EXPECT_NE(pi.fingerprint(), with_file.fingerprint());
  // A missing file is an error at the key.
  try {
    (void)read("[controller]\ncalibration = \"missing.csv\"\n");
    ADD_FAILURE() << "missing calibration file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("opt.toml:7:15: controller.calibration: cannot open"), std::string::npos)
        << e.what();
  }
}

TEST(OptimizeJob, DamagedCheckpointIsBadInputNamingFileAndKey) {
  const auto dir = fresh_dir("damaged_checkpoint");
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "pareto.csv", "earlier result\n");
  const jobs::OptimizeSettings s = settings_of(kTiny, 1);         // 2 generations, 1 ms grid
  const std::string fingerprint = "\"" + s.fingerprint() + "\"";  // no character in it needs escaping
  const auto checkpoint = [&](const std::string& generation, const std::string& evaluations, const std::string& cache) {
    return "{\"format\": \"amtcal-optimize-checkpoint 1\", \"fingerprint\": " + fingerprint +
           ", \"generation\": " + generation + ", \"evaluations\": " + evaluations + ", \"wall_s\": 1.5, \"cache\": [" +
           cache + "]}";
  };
  const std::string ok = "[[100, 150, 100], true, [2.5, 330], \"\"]";
  const std::string failed = "[[75, 75, 75], false, [], \"not engaged\"]";
  const auto rejected_key = [&](const std::string& text) {
    write_file_atomically(dir / "checkpoint.json", text);
    try {
      // The checkpoint is read before anything is simulated.
      (void)jobs::run_optimize(s, dir, true, {});
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), (dir / "checkpoint.json").string());
      return e.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(rejected_key(checkpoint("-1", "2", ok + ", " + failed)), "generation") << "would read as 2^64 - 1";
  EXPECT_EQ(rejected_key(checkpoint("3", "2", ok)), "generation") << "beyond the configured 2 generations";
  EXPECT_EQ(rejected_key(checkpoint("1", "-2", ok)), "evaluations");
  EXPECT_EQ(rejected_key(checkpoint("1", "0", ok)), "cache") << "more distinct evaluations than evaluations";
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[-5, 150, 100], true, [2.5, 330], \"\"]")), "cache[0][0]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[1e308, 150, 100], true, [2.5, 330], \"\"]")), "cache[0][0]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[100.5, 150, 100], true, [2.5, 330], \"\"]")), "cache[0][0]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[100, 150], true, [2.5, 330], \"\"]")), "cache[0][0]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[100, 150, 100], true, [2.5], \"\"]")), "cache[0][2]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[100, 150, 100], true, [], \"\"]")), "cache[0][2]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", "[[100, 150, 100], false, [], \"\"]")), "cache[0][3]");
  EXPECT_EQ(rejected_key(checkpoint("1", "2", ok + ", " + ok)), "cache[1][0]") << "the same x twice";
  EXPECT_EQ(rejected_key(checkpoint("\"1\"", "2", ok)), "generation");

  // On the command line: exit 2, one line naming file and key, the directory byte-identical.
  write_file_atomically(dir / "checkpoint.json", checkpoint("-1", "2", ok));
  write_file_atomically(dir / "config.toml", kTiny);
  const auto before = amtcal::test::files_under(dir);
  const CliResult r =
      run_cli("optimize --resume --config " + (dir / "config.toml").string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find((dir / "checkpoint.json").string() + ": generation: must be an integer >= 0"), std::string::npos)
      << r.out;
  EXPECT_EQ(amtcal::test::files_under(dir), before);
  EXPECT_TRUE(amtcal::test::leftovers(dir).empty());
}
