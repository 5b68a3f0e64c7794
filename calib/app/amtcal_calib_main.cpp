// amtcal-calib: the one calibration executable. Subcommands: evaluate (more follow:
// tune, optimize, compare, campaign); each has its own --help. Exit code 0 = success,
// 1 = the job ran but its result is a failure (e.g. the shift did not complete),
// 2 = bad input (file, line, field in the message).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <optional>

#include "amtcal/calib/criteria_report.hpp"
#include "amtcal/calib/input_error.hpp"
#include "amtcal/calib/trace_csv.hpp"

namespace {

struct EvaluateOptions {
  std::string trace_path;
  bool json = false;
  std::optional<double> neutral_mm, sync_mm, end_mm, synchronized_rad_s;
  std::optional<int> k_sign;
};

void add_evaluate(CLI::App& app, EvaluateOptions& o) {
  CLI::App* cmd = app.add_subcommand("evaluate", "Shift-quality criteria (thesis ch. 4) of a CSV trace (docs/TRACE_FORMAT.md)");
  cmd->add_option("trace", o.trace_path, "CSV trace file")->required();
  cmd->add_flag("--json", o.json, "print the criteria as one JSON object (units in the keys)");
  cmd->add_option("--neutral-mm", o.neutral_mm, "neutral position, overrides the file's metadata");
  cmd->add_option("--sync-mm", o.sync_mm, "synchronization position, overrides the file's metadata");
  cmd->add_option("--end-mm", o.end_mm, "end (engaged) position, overrides the file's metadata");
  cmd->add_option("--synchronized-rad-s", o.synchronized_rad_s, "|delta omega| counted as synchronized");
  cmd->add_option("--k-sign", o.k_sign, "-1 upshift, +1 downshift (default: from the sign of delta omega)")
      ->check(CLI::IsMember({-1, 1}));
}

int run_evaluate(const EvaluateOptions& o) {
  amtcal::calib::TraceFile file = amtcal::calib::read_trace_csv(o.trace_path);
  amtcal::calib::EvaluationSettings& s = file.settings;
  if (o.neutral_mm) s.neutral_position_mm = *o.neutral_mm;
  if (o.sync_mm) s.sync_position_mm = *o.sync_mm;
  if (o.end_mm) s.end_position_mm = *o.end_mm;
  if (o.synchronized_rad_s) s.synchronized_speed_rad_s = *o.synchronized_rad_s;
  if (o.k_sign) s.k_sign = *o.k_sign;
  const amtcal::calib::ShiftCriteria c = amtcal::calib::evaluate_shift(file.trace, s);
  if (o.json) {
    fmt::print("{}\n", amtcal::calib::criteria_to_json(c));
  } else {
    fmt::print("{}: {}", o.trace_path, amtcal::calib::criteria_to_text(c));
  }
  return c.shift_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"amtcal-calib: model-based shift-quality calibration for automated transmissions"};
  app.set_version_flag("--version", std::string("amtcal-calib ") + AMTCAL_VERSION);
  app.require_subcommand(0, 1);
  EvaluateOptions evaluate;
  add_evaluate(app, evaluate);
  CLI11_PARSE(app, argc, argv);
  try {
    if (app.got_subcommand("evaluate")) return run_evaluate(evaluate);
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
