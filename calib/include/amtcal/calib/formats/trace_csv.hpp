// CSV trace files (docs/TRACE_FORMAT.md): the format amtcal-sil writes and
// `amtcal-calib evaluate` reads, so a measured log from a car is evaluated by the same code.
#ifndef AMTCAL_CALIB_TRACE_CSV_HPP
#define AMTCAL_CALIB_TRACE_CSV_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/calib/quality/shift_trace.hpp"

namespace amtcal::calib {

struct TraceFile {
  ShiftTrace trace;
  EvaluationSettings settings;  ///< defaults, overridden by the file's "# key=value" metadata
  std::string name;             ///< the file name errors report
  int header_line = 0;          ///< line number of the column header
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
};

/// The same with extra columns; throws std::invalid_argument for a length mismatch or a name
/// that clashes with a trace column.
std::string format_trace_csv(const ShiftTrace& trace, const EvaluationSettings& settings,
                             const std::vector<ExtraColumn>& extra);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TRACE_CSV_HPP
