// amtcal-calib: the one calibration executable. Subcommands (one file each, commands.hpp):
// evaluate, convert, compare, tune, optimize, campaign. Exit codes as every amtcal executable
// (calib/cli/command_line.hpp, README "Exit codes"); long jobs stopped by SIGINT/SIGTERM at a
// safe point exit 128 + n (stop_signals.hpp).
#include <fmt/core.h>

#include <string>
#include <vector>

#include "amtcal/calib/cli/command_line.hpp"
#include "commands.hpp"

namespace amtcal::calib::app {

void add_job_options(CLI::App& cmd, std::string& config_path, const std::string& config_help, std::string& out_dir,
                     const std::string& out_help) {
  cmd.add_option("--config", config_path, config_help)->required()->check(cli::input_file());
  cmd.add_option("--out", out_dir, out_help)->required()->check(cli::output_directory());
}

}  // namespace amtcal::calib::app

int main(int argc, char** argv) {
  using namespace amtcal::calib::app;
  CLI::App app{"amtcal-calib: model-based shift-quality calibration for automated transmissions"};
  app.set_version_flag("--version", std::string("amtcal-calib ") + AMTCAL_VERSION);
  app.require_subcommand(0, 1);
  const std::vector<Command> commands{add_evaluate_command(app), add_convert_command(app),  add_compare_command(app),
                                      add_tune_command(app),     add_optimize_command(app), add_campaign_command(app)};
  return amtcal::calib::cli::run_main(app, argc, argv, [&] {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    fmt::print("{}", app.help());
    return 0;
  });
}
