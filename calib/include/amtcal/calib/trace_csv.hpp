// CSV trace files (docs/TRACE_FORMAT.md): the format amtcal-sil writes and
// `amtcal-calib evaluate` reads, so a measured log from a car is evaluated by the same code.
#ifndef AMTCAL_CALIB_TRACE_CSV_HPP
#define AMTCAL_CALIB_TRACE_CSV_HPP

#include <filesystem>
#include <string>

#include "amtcal/calib/shift_quality.hpp"
#include "amtcal/calib/shift_trace.hpp"

namespace amtcal::calib {

struct TraceFile {
  ShiftTrace trace;
  EvaluationSettings settings;  ///< defaults, overridden by the file's "# key=value" metadata
};

/// Throws InputError (file:line:column: field: reason) for anything malformed.
TraceFile read_trace_csv(const std::filesystem::path& path);

/// Parses text as if read from a file named `name` (tests, in-memory logs).
TraceFile parse_trace_csv(const std::string& text, const std::string& name);

/// CSV text of a trace with its evaluation settings as metadata; numbers round-trip exactly.
std::string format_trace_csv(const ShiftTrace& trace, const EvaluationSettings& settings);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TRACE_CSV_HPP
