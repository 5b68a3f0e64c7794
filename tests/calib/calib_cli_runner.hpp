// Runs amtcal-calib (AMTCAL_CALIB_EXE, set by the test's CMake target) with arguments and
// returns its exit code and combined stdout/stderr, for the CLI tests.
#ifndef AMTCAL_TESTS_CALIB_CALIB_CLI_RUNNER_HPP
#define AMTCAL_TESTS_CALIB_CALIB_CLI_RUNNER_HPP

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace amtcal::test {

struct CliResult {
  int exit_code;
  std::string out;
};

inline CliResult run_calib_cli(const std::string& args) {
  const std::string cmd = std::string(AMTCAL_CALIB_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe.get()) != nullptr) out += buf.data();
  const int status = pclose(pipe.release());
  return CliResult{WEXITSTATUS(status), out};
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_CALIB_CALIB_CLI_RUNNER_HPP
