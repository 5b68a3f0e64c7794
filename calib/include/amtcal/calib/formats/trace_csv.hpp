// CSV trace files (docs/TRACE_FORMAT.md): the format amtcal-sil writes and
// `amtcal-calib evaluate` reads, so a measured log from a car is evaluated by the same code.
#ifndef AMTCAL_CALIB_TRACE_CSV_HPP
#define AMTCAL_CALIB_TRACE_CSV_HPP

#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/calib/quality/shift_trace.hpp"

namespace amtcal::calib {

/// The free text a trace file starts with (CSV comment line, MDF4 header comment).
inline constexpr const char* kTraceFormatTag = "amtcal-trace 1 (docs/TRACE_FORMAT.md)";

struct TraceFile {
  ShiftTrace trace;
  EvaluationSettings settings;          ///< defaults, overridden by the file's "# key=value" metadata
  std::string name;                     ///< the file name errors report
  int header_line = 0;                  ///< line number of the column header
  std::set<std::string> metadata_keys;  ///< the metadata keys the file gave (the rest are defaults)
};

/// Throws InputError (file:line:column: field: reason) for anything malformed.
TraceFile read_trace_csv(const std::filesystem::path& path);

/// Parses text as if read from a file named `name` (tests, in-memory logs).
TraceFile parse_trace_csv(const std::string& text, const std::string& name);

/// Throws InputError (file:line: field: reason) when file.settings.acceleration_source needs what
/// the file lacks: seat_accel_m_s2 for the seat source; output_shaft_speed_rpm or the metadata
/// field output_speed_to_road_m_rad for the output-speed source. Call it after applying
/// command-line overrides, before evaluate_shift.
void check_acceleration_source(const TraceFile& file);

/// CSV text of a trace with its evaluation settings as metadata; numbers round-trip exactly.
std::string format_trace_csv(const ShiftTrace& trace, const EvaluationSettings& settings);

/// A further column written after the trace's own (the reader ignores unknown names).
struct ExtraColumn {
  std::string name;                   ///< unit in the name, e.g. pcv1_current_A
  const std::vector<double>* values;  ///< as many samples as the trace
  std::string unit;                   ///< the unit the name ends in, e.g. A (MDF4 channels carry it)
};

/// The same with extra columns; throws std::invalid_argument for a length mismatch or a name
/// that clashes with a trace column.
std::string format_trace_csv(const ShiftTrace& trace, const EvaluationSettings& settings,
                             const std::vector<ExtraColumn>& extra);

/// The metadata keys and their text, in the order a trace file writes them (CSV "# key=value"
/// lines, MDF4 header properties): every writer takes them from here.
std::vector<std::pair<std::string, std::string>> trace_metadata(const EvaluationSettings& settings);

/// Whether `key` is one of the metadata keys above.
bool is_trace_metadata_key(std::string_view key);

/// Sets the setting `key` from its text with the checks of the CSV reader; throws InputError
/// (file:line: key: reason) for an unknown key or a bad value.
void apply_trace_metadata(const std::string& file, int line, const std::string& key, std::string_view value,
                          EvaluationSettings& settings);

/// One column of a trace file: time_s first, the trace's present columns, then the extras.
struct TraceOutputColumn {
  std::string name, unit;
  const std::vector<double>* values;
};

/// The columns every trace writer emits (CSV and MDF4); throws std::invalid_argument as
/// format_trace_csv does.
std::vector<TraceOutputColumn> trace_output_columns(const ShiftTrace& trace, const std::vector<ExtraColumn>& extra);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TRACE_CSV_HPP
