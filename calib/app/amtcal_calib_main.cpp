// amtcal-calib: the one calibration executable. Subcommands (one file each, commands.hpp):
// evaluate, compare, tune, optimize, campaign. Exit code 0 = success, 1 = the job
// ran but its result is a failure, 2 = bad input (file, line, field in the message), 128 + n =
// a long job stopped by signal n at a safe point (130 SIGINT, 143 SIGTERM; stop_signals.hpp).
#include <fmt/core.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <vector>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/jobs/stop_request.hpp"
#include "commands.hpp"
#include "stop_signals.hpp"

namespace amtcal::calib::app {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", "cannot open for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace amtcal::calib::app

int main(int argc, char** argv) {
  using namespace amtcal::calib::app;
  CLI::App app{"amtcal-calib: model-based shift-quality calibration for automated transmissions"};
  app.set_version_flag("--version", std::string("amtcal-calib ") + AMTCAL_VERSION);
  app.require_subcommand(0, 1);
  const std::vector<Command> commands{add_evaluate_command(app), add_compare_command(app), add_tune_command(app),
                                      add_optimize_command(app), add_campaign_command(app)};
  CLI11_PARSE(app, argc, argv);
  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const amtcal::calib::jobs::Interrupted& e) {
    const int sig = e.signal_number();
    const std::string name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal " + std::to_string(sig);
    fmt::print(stderr, "amtcal-calib: interrupted by {}: {}\n", name, e.what());
    return interrupted_exit_code(sig);
  } catch (const amtcal::calib::InputError& e) {
    fmt::print(stderr, "amtcal-calib: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "amtcal-calib: error: {}\n", e.what());
    return 2;
  }
  fmt::print("{}", app.help());
  return 0;
}
