// amtcal-calib evaluate TRACE.csv|TRACE.mf4: the shift-quality criteria of a trace or an MDF4
// measurement (docs/TRACE_FORMAT.md).
#include <fmt/core.h>

#include <memory>
#include <optional>

#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "amtcal/calib/formats/trace_mdf4.hpp"
#include "amtcal/calib/quality/criteria_report.hpp"
#include "commands.hpp"

namespace amtcal::calib::app {
namespace {

struct EvaluateOptions {
  std::string trace_path;
  std::string mapping_path;
  bool json = false;
  std::optional<double> neutral_mm, sync_mm, end_mm, synchronized_rad_s, dog_contact_mm, max_dw_at_engagement_rad_s;
  std::optional<int> k_sign;
  std::string acceleration = "seat";
};

/// An MDF4 measurement's phase positions come from its header or from their options.
void check_mdf4_positions(const TraceFile& file, const EvaluateOptions& o) {
  const char* const options[] = {"--neutral-mm", "--sync-mm", "--end-mm"};
  const bool given[] = {o.neutral_mm.has_value(), o.sync_mm.has_value(), o.end_mm.has_value()};
  for (std::size_t k = 0; k < kMdf4RequiredMetadata.size(); ++k) {
    if (!given[k] && file.metadata_keys.count(kMdf4RequiredMetadata[k]) == 0) {
      throw InputError(
          file.name, 0, 0, kMdf4RequiredMetadata[k],
          std::string("missing: neither in the MDF header's common_properties nor given with ") + options[k]);
    }
  }
}

int run_evaluate(const EvaluateOptions& o) {
  TraceFile file = read_trace_file(o.trace_path, o.mapping_path);
  if (is_mdf4_path(o.trace_path)) check_mdf4_positions(file, o);
  EvaluationSettings& s = file.settings;
  if (o.neutral_mm) s.neutral_position_mm = *o.neutral_mm;
  if (o.sync_mm) s.sync_position_mm = *o.sync_mm;
  if (o.end_mm) s.end_position_mm = *o.end_mm;
  if (o.synchronized_rad_s) s.synchronized_speed_rad_s = *o.synchronized_rad_s;
  if (o.dog_contact_mm) s.dog_contact_position_mm = *o.dog_contact_mm;
  if (o.max_dw_at_engagement_rad_s) s.max_dw_at_engagement_rad_s = *o.max_dw_at_engagement_rad_s;
  if (o.k_sign) s.k_sign = *o.k_sign;
  s.acceleration_source = *acceleration_source_from_name(o.acceleration);
  check_acceleration_source(file);
  const ShiftCriteria c = evaluate_shift(file.trace, s);
  if (o.json) {
    fmt::print("{}\n", criteria_to_json(c));
  } else {
    fmt::print("{}: {}", o.trace_path, criteria_to_text(c));
  }
  return c.shift_ok ? 0 : 1;
}

}  // namespace

Command add_evaluate_command(CLI::App& parent) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "evaluate", "Shift-quality criteria (thesis ch. 4) of a CSV trace or an MDF4 measurement (docs/TRACE_FORMAT.md)");
  cmd->add_option("trace", o->trace_path, "CSV trace or MDF4 file (.mf4)")->required()->check(cli::input_file());
  cmd->add_option("--mapping", o->mapping_path,
                  "MDF4 only: TOML mapping of the measurement's channels onto the trace columns (default: the "
                  "columns' own names)")
      ->check(cli::input_file());
  cmd->add_flag("--json", o->json, "print the criteria as one JSON object (units in the keys)");
  cmd->add_option("--neutral-mm", o->neutral_mm, "neutral position, overrides the file's metadata")
      ->check(cli::finite());
  cmd->add_option("--sync-mm", o->sync_mm, "synchronization position, overrides the file's metadata")
      ->check(cli::finite());
  cmd->add_option("--end-mm", o->end_mm, "end (engaged) position, overrides the file's metadata")->check(cli::finite());
  cmd->add_option("--synchronized-rad-s", o->synchronized_rad_s, "|delta omega| counted as synchronized")
      ->check(cli::positive());
  cmd->add_option("--dog-contact-mm", o->dog_contact_mm,
                  "where the sleeve meets the gear's dogs (sensor frame): evaluates dw_at_engagement_rad_s")
      ->check(cli::finite());
  cmd->add_option("--max-dw-at-engagement-rad-s", o->max_dw_at_engagement_rad_s,
                  "largest |delta omega| the dogs may meet with (default 8)")
      ->check(cli::positive());
  cmd->add_option("--k-sign", o->k_sign, "-1 upshift, +1 downshift (default: from the sign of delta omega)")
      ->check(cli::finite())
      ->check(CLI::IsMember({-1, 1}));
  cmd->add_option("--acceleration", o->acceleration,
                  "a(t) of D, apos, jpos, jneg: seat (seat_accel_m_s2, default) or output-speed (the thesis bench: "
                  "output_speed_to_road_m_rad * d(output_shaft_speed)/dt, 20 Hz low-passed)")
      ->check(CLI::IsMember({"seat", "output-speed"}));
  return {cmd, [o] { return run_evaluate(*o); }};
}

}  // namespace amtcal::calib::app
