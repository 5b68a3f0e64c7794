// amtcal-lcm2csv LOG.lcmlog --out TRACE.csv: an LCM log of amtcal telemetry (lcm-logger,
// file:// provider) as a CSV shift trace (docs/TRACE_FORMAT.md) that `amtcal-calib evaluate`
// reads. Exit code 0 = written, 2 = bad input (unreadable or malformed log, undecodable event,
// too few samples, bad option), with the reason on one line of stderr (calib/cli/command_line.hpp).
#include <fmt/core.h>

#include <optional>
#include <string>

#include "amtcal/bus/lcm_log_trace.hpp"
#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"

int main(int argc, char** argv) {
  namespace cli = amtcal::calib::cli;
  CLI::App app{"amtcal-lcm2csv: an LCM log of amtcal telemetry as a CSV shift trace (docs/BUSES.md)"};
  std::string log_path, out_path;
  std::optional<double> neutral_mm, sync_mm, end_mm;
  app.add_option("log", log_path, "LCM log file (lcm-logger or file:// provider)")
      ->required()
      ->check(cli::input_file());
  app.add_option("--out", out_path, "CSV trace to write (atomically)")->required()->check(cli::output_file());
  app.add_option("--neutral-mm", neutral_mm, "neutral position written as metadata (default 20)")->check(cli::finite());
  app.add_option("--sync-mm", sync_mm, "synchronization position written as metadata (default 23.1)")
      ->check(cli::finite());
  app.add_option("--end-mm", end_mm, "end (engaged) position written as metadata (default 27)")->check(cli::finite());
  return cli::run_main(app, argc, argv, [&] {
    const amtcal::bus::LogTrace log = amtcal::bus::read_lcm_log_trace(log_path);
    if (log.trace.size() < 3) {
      throw amtcal::calib::InputError(
          log_path, 0, 0, "", std::to_string(log.trace.size()) + " usable plant_state samples (need at least 3)");
    }
    amtcal::calib::EvaluationSettings settings;
    if (neutral_mm) settings.neutral_position_mm = *neutral_mm;
    if (sync_mm) settings.sync_position_mm = *sync_mm;
    if (end_mm) settings.end_position_mm = *end_mm;
    amtcal::calib::write_file_atomically(out_path, amtcal::calib::format_trace_csv(log.trace, settings));
    fmt::print("{}: {} samples from {} plant_state and {} tcu_state messages ({} dropped, {} other events)\n", out_path,
               log.trace.size(), log.plant_messages, log.tcu_messages, log.dropped_samples, log.other_events);
    return cli::kExitOk;
  });
}
