// SIGINT / SIGTERM during amtcal-calib's long jobs (calib/app/stop_signals.hpp): the job, a
// child process here, stops at its next safe point, exits 128 + signal with one line saying so,
// leaves no temporary directory and leaves the output directory's previous contents as they were
// (optimize keeps its checkpoint, campaign its finished points, for the resume).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/jobs/tune_job.hpp"
#include "amtcal/tcu/actuator_calibration.hpp"
#include "child_process.hpp"
#include "scratch_dir.hpp"
#include "text_file.hpp"

namespace fs = std::filesystem;
using namespace amtcal;

namespace {

using amtcal::test::read_text;

struct SignalledRun {
  bool saw_progress = false;
  int status = -1;     ///< waitpid status, -1: still running at the deadline (then killed)
  std::string output;  ///< stdout and stderr
};

/// Starts amtcal-calib with args, waits until its output shows `progress` (the job is in its
/// long phase), sends `signal_number` and waits for the exit. Generous deadlines: a sanitizer
/// build runs the SiL ~10x slower.
SignalledRun run_and_signal(const std::vector<std::string>& args, const fs::path& log, const std::string& progress,
                            int signal_number) {
  std::vector<std::string> argv{AMTCAL_CALIB_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  test::ChildProcess child(test::spawn(argv, log.string(), true));
  SignalledRun r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!r.saw_progress && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    r.saw_progress = read_text(log).find(progress) != std::string::npos;
  }
  if (r.saw_progress) {
    ::kill(child.pid(), signal_number);
    r.status = child.wait_exit(std::chrono::minutes(5));
  }
  r.output = read_text(log);
  return r;
}

/// An output directory holding an earlier result.
fs::path prepared_out(const test::ScratchDir& scratch) {
  const fs::path out = scratch.subdir("out");
  calib::write_file_atomically(out / "marker.txt", "previous result\n");
  return out;
}

/// Only marker.txt (and the names in `also`) in out, marker unchanged; no temp dir beside it.
void expect_previous_contents(const fs::path& out, const std::vector<std::string>& also = {}) {
  EXPECT_EQ(read_text(out / "marker.txt"), "previous result\n");
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "marker.txt" || std::find(also.begin(), also.end(), name) != also.end())
        << "appeared in the output directory: " << name;
  }
  for (const auto& e : fs::recursive_directory_iterator(out.parent_path())) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "temp dir left: " << e.path();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temp file left: " << e.path();
  }
}

void expect_exit(const SignalledRun& r, int code) {
  ASSERT_TRUE(r.saw_progress) << r.output;
  ASSERT_TRUE(WIFEXITED(r.status)) << "status " << r.status << ":\n" << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), code) << r.output;
}

}  // namespace

TEST(JobInterrupt, TuneStopsBetweenGenerationsOnSigint) {
  const test::ScratchDir scratch("interrupt_tune");
  const fs::path out = prepared_out(scratch);
  // 200 generations of 4: far more than the test waits for.
  calib::write_file_atomically(scratch / "tune.toml",
                               "[tune]\nseed = 2\nthreads = 1\ncompare = false\n"
                               "[[tune.stage]]\nname = \"fsmpc\"\nkind = \"parameters\"\n"
                               "parameters = [\"asmc.fsmpc.c1_per_s\"]\nsmpc = false\nfuzzy = false\n"
                               "t1_ms = [92]\nt2_ms = [182]\nt3_ms = [84]\n"
                               "[tune.stage.ga]\npopulation = 4\ngenerations = 200\n");
  const SignalledRun r = run_and_signal({"tune", "--config", (scratch / "tune.toml").string(), "--out", out.string()},
                                        scratch / "log.txt", "tune: stage 1/1", SIGINT);
  expect_exit(r, 130);
  EXPECT_NE(r.output.find("amtcal-calib: interrupted by SIGINT: tune stopped after generation "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("/200 of stage 1/1 (fsmpc); nothing written\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("tune: wrote"), std::string::npos) << r.output;
  expect_previous_contents(out);
}

TEST(JobInterrupt, OptimizeStopsAfterACheckpointOnSigintAndKeepsIt) {
  const test::ScratchDir scratch("interrupt_optimize");
  const fs::path out = prepared_out(scratch);
  calib::write_file_atomically(scratch / "opt.toml",
                               "[optimize]\nalgorithm = \"mlia-gp-hm\"\nseed = 7\npopulation = 12\ngenerations = 200\n"
                               "threads = 1\n");
  const SignalledRun r =
      run_and_signal({"optimize", "--config", (scratch / "opt.toml").string(), "--out", out.string()},
                     scratch / "log.txt", " generation ", SIGINT);
  expect_exit(r, 130);
  EXPECT_NE(r.output.find("amtcal-calib: interrupted by SIGINT: optimize stopped after generation "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("checkpoint.json kept (--resume continues)"), std::string::npos) << r.output;
  // The checkpoint is the one new file: a complete JSON document for --resume.
  expect_previous_contents(out, {"checkpoint.json"});
  const std::string checkpoint = read_text(out / "checkpoint.json");
  EXPECT_EQ(checkpoint.rfind("{", 0), 0U);
  EXPECT_EQ(checkpoint.back(), '}');
  EXPECT_NE(checkpoint.find("amtcal-optimize-checkpoint 1"), std::string::npos);
}

TEST(JobInterrupt, CampaignStartsNoFurtherPointOnSigtermAndKeepsTheFinishedOnes) {
  const test::ScratchDir scratch("interrupt_campaign");
  const fs::path out = prepared_out(scratch);
  // One thread: the points run one after another; the signal comes after the first finished.
  const SignalledRun r = run_and_signal({"campaign", "--config", std::string(AMTCAL_CAMPAIGN_CONFIG), "--out",
                                         out.string(), "--threads", "1", "--created", "2026-01-01T00:00:00Z"},
                                        scratch / "log.txt", "(1/4): done", SIGTERM);
  expect_exit(r, 143);
  EXPECT_NE(r.output.find("amtcal-calib: interrupted by SIGTERM: campaign stopped after "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(" of 4 pending points"), std::string::npos) << r.output;
  // Only the state of the finished point(s), kept for the resume: no maps, fronts or summary.
  expect_previous_contents(out, {"state"});
  EXPECT_FALSE(fs::is_empty(out / "state"));
}

TEST(JobInterrupt, TuneWritePhaseRemovesItsTemporaryDirectoryOnAStopRequest) {
  // The last safe point of tune: all files are in the temporary directory, nothing swapped.
  const test::ScratchDir scratch("interrupt_tune_write");
  const fs::path out = prepared_out(scratch);
  calib::jobs::TuneOutcome outcome;
  outcome.tuned = tcu::hand_tuned_actuator_calibration();
  outcome.summary = "summary\n";
  try {
    calib::jobs::write_tune_outputs(out, outcome, "# config\n", "tune.toml", [] { return SIGINT; });
    ADD_FAILURE() << "the stop request was ignored";
  } catch (const calib::jobs::Interrupted& e) {
    EXPECT_EQ(e.signal_number(), SIGINT);
    EXPECT_EQ(std::string(e.what()), "tune stopped before replacing " + out.string() + "; it is as it was");
  }
  expect_previous_contents(out);
  // Without a request the same call swaps the outputs in (the poll is the only difference); the
  // marker is no tune output and is carried over.
  calib::jobs::write_tune_outputs(out, outcome, "# config\n", "tune.toml", [] { return 0; });
  EXPECT_EQ(read_text(out / "summary.txt"), "summary\n");
  expect_previous_contents(out, {"calibration.csv", "history.csv", "tracking.csv", "summary.txt", "config.toml"});
}
