// Runs amtcal-calib (AMTCAL_CALIB_EXE, set by the test's CMake target) with arguments and
// returns its exit code and combined stdout/stderr, for the CLI tests.
#ifndef AMTCAL_TESTS_CALIB_CALIB_CLI_RUNNER_HPP
#define AMTCAL_TESTS_CALIB_CALIB_CLI_RUNNER_HPP

#include <string>

#include "run_command.hpp"

namespace amtcal::test {

inline CliResult run_calib_cli(const std::string& args) {
  return run_command(std::string(AMTCAL_CALIB_EXE) + " " + args);
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_CALIB_CALIB_CLI_RUNNER_HPP
