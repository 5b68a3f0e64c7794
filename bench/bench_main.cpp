// amtcal-bench's main: Google Benchmark's own, with the exit codes of every amtcal executable
// (calib/cli/command_line.hpp): an unrecognized argument is a usage error (2, not benchmark's 1);
// --help prints benchmark's flags and exits 0.
#include <benchmark/benchmark.h>

#include "amtcal/calib/cli/command_line.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return amtcal::calib::cli::kExitBadInput;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return amtcal::calib::cli::kExitOk;
}
