// The subcommands of amtcal-calib, one file each. A command registers its options on the
// parent app (validated with calib/cli/command_line.hpp) and returns what to run when it is
// chosen: 0 success, 1 the job ran but its result is a failure (e.g. the shift did not complete);
// bad input throws (InputError), which the main wrapper turns into exit code 2.
#ifndef AMTCAL_CALIB_APP_COMMANDS_HPP
#define AMTCAL_CALIB_APP_COMMANDS_HPP

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace amtcal::calib::app {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};

/// The options every job command has: --config FILE (a readable job file) and --out DIR (a
/// writable output directory), both required.
void add_job_options(CLI::App& cmd, std::string& config_path, const std::string& config_help, std::string& out_dir,
                     const std::string& out_help);

Command add_evaluate_command(CLI::App& parent);
Command add_convert_command(CLI::App& parent);
Command add_compare_command(CLI::App& parent);
Command add_tune_command(CLI::App& parent);
Command add_optimize_command(CLI::App& parent);
Command add_campaign_command(CLI::App& parent);

}  // namespace amtcal::calib::app

#endif
