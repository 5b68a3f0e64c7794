// amtcal-calib optimize --config FILE --out DIR [--resume]: the shift-trajectory Pareto front.
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/jobs/optimize_job.hpp"
#include "commands.hpp"
#include "stop_signals.hpp"

namespace amtcal::calib::app {
namespace {

struct OptimizeOptions {
  std::string config_path;
  std::string out_dir;
  bool resume = false;
};

int run_optimize_command(const OptimizeOptions& o) {
  const std::string text = read_input_file(o.config_path);
  ConfigFile config = ConfigFile::parse(text, o.config_path);
  const jobs::OptimizeSettings settings = jobs::read_optimize_settings(config);
  const StopSignals signals;  // SIGINT/SIGTERM: stop after the next checkpoint, outputs as they were
  jobs::OptimizeHooks hooks;
  hooks.keep_going = [](std::size_t) { return StopSignals::received() == 0; };
  hooks.progress = [](const std::string& line) {
    fmt::print("optimize: {}\n", line);
    std::fflush(stdout);
  };
  const jobs::OptimizeOutcome outcome = jobs::run_optimize(settings, o.out_dir, o.resume, hooks);
  const std::string checkpoint = (std::filesystem::path(o.out_dir) / "checkpoint.json").string();
  if (outcome.interrupted) {
    throw jobs::Interrupted(StopSignals::received(),
                            fmt::format("optimize stopped after generation {}; {} kept (--resume continues), the "
                                        "other outputs as they were",
                                        outcome.stats.generations, checkpoint));
  }
  if (const int sig = StopSignals::received()) {  // during the final re-simulation: the search is complete
    throw jobs::Interrupted(sig, fmt::format("optimize stopped before writing its outputs; {} holds the finished "
                                             "search (--resume writes them without simulating)",
                                             checkpoint));
  }
  jobs::write_optimize_outputs(o.out_dir, outcome, settings, text);
  fmt::print("optimize: wrote {}/pareto.csv, picks.csv, generations.csv, run.json, summary.txt, config.toml\n",
             o.out_dir);
  return 0;
}

}  // namespace

Command add_optimize_command(CLI::App& parent) {
  auto o = std::make_shared<OptimizeOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "optimize", "MLIA (GP-HM) on the SiL shift: the (D, tsyn) Pareto front of (t1, t2, t3) and the mode picks");
  add_job_options(*cmd, o->config_path, "TOML job file ([optimize] table, docs/MOO.md)", o->out_dir,
                  "output directory (created; files replaced atomically)");
  cmd->add_flag("--resume", o->resume, "continue from DIR/checkpoint.json (same config; threads may differ)");
  return {cmd, [o] { return run_optimize_command(*o); }};
}

}  // namespace amtcal::calib::app
