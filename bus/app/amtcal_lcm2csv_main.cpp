// amtcal-lcm2csv LOG.lcmlog --out TRACE.csv: an LCM log of amtcal telemetry (lcm-logger,
// file:// provider) as a CSV shift trace (docs/TRACE_FORMAT.md) that `amtcal-calib evaluate`
// reads. Exit code 0 = written, 2 = bad input (unreadable log, undecodable event, too few
// samples), with the reason on stderr.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <optional>
#include <string>

#include "amtcal/bus/lcm_log_trace.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"

int main(int argc, char** argv) {
  CLI::App app{"amtcal-lcm2csv: an LCM log of amtcal telemetry as a CSV shift trace (docs/BUSES.md)"};
  std::string log_path, out_path;
  std::optional<double> neutral_mm, sync_mm, end_mm;
  app.add_option("log", log_path, "LCM log file (lcm-logger or file:// provider)")->required();
  app.add_option("--out", out_path, "CSV trace to write (atomically)")->required();
  app.add_option("--neutral-mm", neutral_mm, "neutral position written as metadata (default 20)");
  app.add_option("--sync-mm", sync_mm, "synchronization position written as metadata (default 23.1)");
  app.add_option("--end-mm", end_mm, "end (engaged) position written as metadata (default 27)");
  CLI11_PARSE(app, argc, argv);
  try {
    const amtcal::bus::LogTrace log = amtcal::bus::read_lcm_log_trace(log_path);
    if (log.trace.size() < 3) {
      fmt::print(stderr, "amtcal-lcm2csv: {}: {} usable plant_state samples (need at least 3)\n", log_path,
                 log.trace.size());
      return 2;
    }
    amtcal::calib::EvaluationSettings settings;
    if (neutral_mm) settings.neutral_position_mm = *neutral_mm;
    if (sync_mm) settings.sync_position_mm = *sync_mm;
    if (end_mm) settings.end_position_mm = *end_mm;
    amtcal::calib::write_file_atomically(out_path, amtcal::calib::format_trace_csv(log.trace, settings));
    fmt::print("{}: {} samples from {} plant_state and {} tcu_state messages ({} dropped, {} other events)\n", out_path,
               log.trace.size(), log.plant_messages, log.tcu_messages, log.dropped_samples, log.other_events);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "amtcal-lcm2csv: {}\n", e.what());
    return 2;
  }
}
