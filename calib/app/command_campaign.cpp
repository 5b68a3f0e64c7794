// amtcal-calib campaign --config FILE --out DIR: trajectory maps for a grid of operating points
// (docs/CALIBRATION.md). Under mpirun the points are spread over the ranks; rank 0 writes.
#include <fmt/core.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <optional>

#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/jobs/campaign_config.hpp"
#include "amtcal/calib/jobs/campaign_job.hpp"
#include "amtcal/calib/jobs/campaign_mpi.hpp"
#include "commands.hpp"
#include "stop_signals.hpp"

namespace amtcal::calib::app {
namespace {

struct CampaignOptions {
  std::string config_path;
  std::string out_dir;
  unsigned threads = 0;
  bool threads_given = false;
  std::string created;
};

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

int run_campaign_job(const CampaignOptions& o, jobs::PointDistribution& distribution, unsigned threads,
                     const jobs::StopPoll& stop) {
  const std::string text = read_input_file(o.config_path);
  ConfigFile config = ConfigFile::parse(text, o.config_path);
  jobs::CampaignSettings settings = jobs::read_campaign_settings(config);
  settings.threads = threads;
  jobs::CampaignRunOptions run{
      o.out_dir, {o.created.empty() ? utc_now_iso8601() : o.created, AMTCAL_VERSION}, text, stop};
  if (distribution.is_writer()) {
    fmt::print("campaign '{}': {} maps, {} operating points, {} ({}), output {}\n", settings.name, settings.maps.size(),
               settings.points.size(), settings.optimizer.algorithm, distribution.describe(), o.out_dir);
  }
  const jobs::CampaignReport r = jobs::run_campaign(settings, run, distribution, [](const std::string& line) {
    fmt::print("campaign: {}\n", line);
    std::fflush(stdout);
  });
  int code = 0;
  if (distribution.is_writer()) {
    if (r.outputs_replaced) {
      fmt::print("{}\ncampaign: wrote {}/maps/*.csv, maps.dcm, fronts/*.csv, summary.txt (state in {}/state)\n",
                 r.summary, o.out_dir, o.out_dir);
    } else {
      fmt::print("{}\n", r.summary);
      fmt::print(stderr,
                 "amtcal-calib: campaign: {} of {} operating points failed; the outputs in {} are as they were "
                 "(finished points kept in {}/state, a new run computes only the rest)\n",
                 r.failed, r.points, o.out_dir, o.out_dir);
    }
    code = r.complete() ? 0 : 1;
  }
  return distribution.agree(code);
}

int run_campaign_command(const CampaignOptions& o) {
  if (!jobs::launched_by_mpi()) {
    // Threads: the option, else the config's [campaign] threads (read again inside).
    std::optional<unsigned> threads;
    if (o.threads_given) threads = o.threads;
    if (!threads) {
      ConfigFile config = ConfigFile::parse(read_input_file(o.config_path), o.config_path);
      threads = jobs::read_campaign_settings(config).threads;
    }
    jobs::LocalDistribution local(*threads);
    const StopSignals signals;  // SIGINT/SIGTERM: no new point starts, maps etc. as they were
    return run_campaign_job(o, local, *threads, StopSignals::poll());
  }
  jobs::MpiSession session;
  try {
    unsigned threads = o.threads;
    if (!o.threads_given) {
      ConfigFile config = ConfigFile::parse(read_input_file(o.config_path), o.config_path);
      threads = jobs::read_campaign_settings(config).threads;
    }
    jobs::MpiDistribution mpi(session, threads);
    return run_campaign_job(o, mpi, threads, {});  // mpirun's own signal handling
  } catch (const InputError& e) {
    // Every rank reads the same config, so every rank fails the same way: no abort needed.
    if (session.rank() == 0) fmt::print(stderr, "amtcal-calib: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "amtcal-calib: rank {}: error: {}\n", session.rank(), e.what());
    if (session.size() > 1) jobs::MpiSession::abort_all(2);
    return 2;
  }
}

}  // namespace

Command add_campaign_command(CLI::App& parent) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "campaign", "Optimize a grid of operating points; write trajectory maps (CSV, DCM), fronts and a summary");
  add_job_options(*cmd, o->config_path, "TOML campaign file (docs/CALIBRATION.md)", o->out_dir,
                  "output directory (created; finished points in DIR/state are reused)");
  cmd->add_option_function<unsigned>(
         "--threads", [o](unsigned n) { o->threads = n, o->threads_given = true; },
         "operating points run at once per process (0 = hardware threads); default [campaign] threads")
      ->check(CLI::Range(0U, 256U));
  cmd->add_option("--created", o->created,
                  "the maps' 'created' timestamp (ISO 8601 date or date-time); default: now (UTC). Fixed values give "
                  "byte-identical maps")
      ->check(cli::iso8601());
  return {cmd, [o] { return run_campaign_command(*o); }};
}

}  // namespace amtcal::calib::app
