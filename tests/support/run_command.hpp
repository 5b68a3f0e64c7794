// Runs a shell command line for the CLI tests and returns its exit code and output: stdout and
// stderr together (Stderr::Merge), or stdout alone with stderr dropped (Stderr::Discard, for
// output that is parsed, e.g. JSON). exit_code is -1 when the command did not exit normally.
#ifndef AMTCAL_TESTS_SUPPORT_RUN_COMMAND_HPP
#define AMTCAL_TESTS_SUPPORT_RUN_COMMAND_HPP

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace amtcal::test {

struct CliResult {
  int exit_code;
  std::string out;
};

enum class Stderr { Merge, Discard };

inline CliResult run_command(const std::string& command, Stderr err = Stderr::Merge) {
  const std::string cmd = command + (err == Stderr::Merge ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return CliResult{-1, "popen failed: " + cmd};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) out += buf.data();
  const int status = ::pclose(pipe);
  return CliResult{WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_SUPPORT_RUN_COMMAND_HPP
