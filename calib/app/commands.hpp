// The subcommands of amtcal-calib, one file each. A command registers its options on the
// parent app and returns what to run when it is chosen. Exit codes: 0 success, 1 the job ran
// but its result is a failure (e.g. the shift did not complete), 2 bad input.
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

Command add_evaluate_command(CLI::App& parent);
Command add_compare_command(CLI::App& parent);
Command add_optimize_command(CLI::App& parent);
Command add_tune_command(CLI::App& parent);

/// The whole text of a file, or InputError "file: cannot open for reading".
std::string read_text_file(const std::string& path);

}  // namespace amtcal::calib::app

#endif
