// amtcal-calib tune --config FILE --out DIR: the GA controller tuning of thesis §3.3.2
// (docs/TUNING.md). Progress: one line per generation (stage, generation, best fitness and
// objective — e_NRMS plus the valve-effort term if it is weighted —, evaluations/s, ETA of the stage).
#include <fmt/core.h>

#include <memory>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/jobs/tune_job.hpp"
#include "commands.hpp"
#include "stop_signals.hpp"

namespace amtcal::calib::app {
namespace {

struct TuneOptions {
  std::string config_path;
  std::string out_dir;
  bool quiet = false;
};

void print_progress(const jobs::TuneProgress& p) {
  const std::size_t left = p.ga.max_generations - p.ga.generation;
  const double eta_s = p.ga.evaluations_per_second > 0.0
                           ? static_cast<double>(left * p.offspring_per_generation) / p.ga.evaluations_per_second
                           : 0.0;
  const double best_e = p.ga.best_fitness > 0.0 ? 1.0 / p.ga.best_fitness - 1.0 : 0.0;  // eq. 3.21 inverted
  fmt::print(
      "tune: stage {}/{} {:<14} gen {:>3}/{:<3} best F {:.5f} (objective {:.3f} %) mean F {:.5f}  {:6.1f} eval/s  ETA "
      "{:.0f} s\n",
      p.stage, p.stage_count, p.stage_name, p.ga.generation, p.ga.max_generations, p.ga.best_fitness, 100.0 * best_e,
      p.ga.mean_fitness, p.ga.evaluations_per_second, eta_s);
  std::fflush(stdout);
}

int run_tune_command(const TuneOptions& o) {
  const std::string text = read_input_file(o.config_path);
  ConfigFile config = ConfigFile::parse(text, o.config_path);
  const jobs::TuneSettings settings = jobs::read_tune_settings(config);
  const StopSignals signals;  // SIGINT/SIGTERM: stop at a safe point, DIR as it was
  const jobs::TuneOutcome outcome = jobs::run_tune(settings, o.quiet ? nullptr : print_progress, StopSignals::poll());
  // The config as given, plus the seeds the stages used (defaults included).
  std::string used = text;
  if (!used.empty() && used.back() != '\n') used += "\n";
  used += "# amtcal-calib tune: GA seeds used:";
  for (const jobs::TuneStageSettings& st : settings.stages) used += fmt::format(" {}={}", st.name, st.ga.seed);
  used += "\n";
  jobs::write_tune_outputs(o.out_dir, outcome, used, o.config_path, StopSignals::poll());
  fmt::print("{}\ntune: wrote {}/calibration.csv, history.csv, tracking.csv, summary.txt, config.toml\n",
             outcome.summary, o.out_dir);
  return 0;
}

}  // namespace

Command add_tune_command(CLI::App& parent) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "tune", "GA controller tuning (thesis §3.3.2: SMSC+FSMPC, SMPC, fuzzy rules); writes calibration.csv");
  add_job_options(*cmd, o->config_path, "TOML job file ([tune] table, docs/TUNING.md)", o->out_dir,
                  "output directory (replaced as a whole when the job succeeds)");
  cmd->add_flag("--quiet", o->quiet, "no per-generation progress");
  return {cmd, [o] { return run_tune_command(*o); }};
}

}  // namespace amtcal::calib::app
