// amtcal-calib convert IN OUT: a trace rewritten between CSV and MDF4 (by the extensions), e.g. a
// measurement's mapped channels on the 1 ms grid as a CSV trace (docs/TRACE_FORMAT.md).
#include <fmt/core.h>

#include <memory>

#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/trace_mdf4.hpp"
#include "commands.hpp"

namespace amtcal::calib::app {
namespace {

struct ConvertOptions {
  std::string in_path, out_path, mapping_path;
};

int run_convert(const ConvertOptions& o) {
  const TraceFile file = read_trace_file(o.in_path, o.mapping_path);
  if (is_mdf4_path(o.in_path)) {
    // The output carries every setting; one the measurement lacks would be another car's default.
    for (const char* key : kMdf4RequiredMetadata) {
      if (file.metadata_keys.count(key) == 0) {
        throw InputError(file.name, 0, 0, key, "missing from the MDF header's common_properties");
      }
    }
  }
  write_file_atomically(o.out_path, is_mdf4_path(o.out_path) ? format_trace_mdf4(file.trace, file.settings)
                                                             : format_trace_csv(file.trace, file.settings));
  fmt::print("{} -> {} ({} samples)\n", o.in_path, o.out_path, file.trace.size());
  return 0;
}

}  // namespace

Command add_convert_command(CLI::App& parent) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "convert", "Rewrite a trace between CSV and MDF4 (.mf4), by the extensions (docs/TRACE_FORMAT.md)");
  cmd->add_option("in", o->in_path, "CSV trace or MDF4 file")->required()->check(cli::input_file());
  cmd->add_option("out", o->out_path, "CSV trace or MDF4 file to write")->required()->check(cli::output_file());
  cmd->add_option("--mapping", o->mapping_path,
                  "MDF4 input only: TOML mapping of the channels onto the trace columns (docs/TRACE_FORMAT.md)")
      ->check(cli::input_file());
  return {cmd, [o] { return run_convert(*o); }};
}

}  // namespace amtcal::calib::app
