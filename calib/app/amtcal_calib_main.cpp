// amtcal-calib: the one calibration executable. Subcommands are added as the calibration
// issues land (evaluate, tune, optimize, compare, campaign); each has its own --help.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

int main(int argc, char** argv) {
  CLI::App app{"amtcal-calib: model-based shift-quality calibration for automated transmissions"};
  app.set_version_flag("--version", std::string("amtcal-calib ") + AMTCAL_VERSION);
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) {
    fmt::print("{}", app.help());
  }
  return 0;
}
