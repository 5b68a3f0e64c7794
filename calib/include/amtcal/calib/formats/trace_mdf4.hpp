// Traces as ASAM MDF4 files (docs/TRACE_FORMAT.md "MDF4 measurements"): amtcal-sil writes the
// CSV trace's columns, units and metadata as one MDF4 channel group; `amtcal-calib evaluate`
// reads a measurement's channels through a mapping onto the trace columns, checks their units
// and resamples them onto the TCU's 1 ms grid.
#ifndef AMTCAL_CALIB_TRACE_MDF4_HPP
#define AMTCAL_CALIB_TRACE_MDF4_HPP

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/calib/formats/mdf4_reader.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"

namespace amtcal::calib {

/// The TCU's task period: the grid a measurement is resampled onto.
inline constexpr double kTraceSamplePeriod_s = 1e-3;

/// True for the extensions .mf4 and .mdf (any case).
bool is_mdf4_path(const std::filesystem::path& path);

/// MDF4 bytes of the trace: the columns, units and metadata format_trace_csv writes.
std::string format_trace_mdf4(const ShiftTrace& trace, const EvaluationSettings& settings,
                              const std::vector<ExtraColumn>& extra = {});

/// One trace column read from a measurement channel.
struct ChannelMapping {
  std::string column;              ///< a trace column (kShiftTraceColumns), not time_s
  std::string channel;             ///< the channel's name in the MDF file
  std::vector<std::string> units;  ///< the units the channel may carry (the first is reported)
  bool required = true;            ///< false: skipped when the file lacks the channel
};

/// Every trace column under its own name with the trace format's unit (a file amtcal-sil wrote).
std::vector<ChannelMapping> default_channel_mapping();

/// The TOML mapping file: [columns.<trace column>] channel = "...", unit = "...". Throws
/// InputError (file:line:column: field: reason).
std::vector<ChannelMapping> read_channel_mapping(const std::filesystem::path& path);

/// The trace of a measurement: mapped channels on the 1 ms grid, settings from the header's
/// common_properties (the keys of the CSV metadata). Throws InputError or mdf4::Mdf4Error.
TraceFile trace_from_mdf4(const mdf4::Measurement& m, const std::string& file,
                          const std::vector<ChannelMapping>& mapping);

TraceFile read_trace_mdf4(const std::filesystem::path& path, const std::vector<ChannelMapping>& mapping);

/// A CSV trace, or an MDF4 measurement by the extension through the mapping file (empty: the
/// default mapping); a mapping file for a CSV trace is an InputError.
TraceFile read_trace_file(const std::filesystem::path& path, const std::string& mapping_path);

/// The settings an MDF4 measurement has no default for: each must come from the header's
/// common_properties or from the command line, never silently from another car's values.
inline constexpr std::array<const char*, 3> kMdf4RequiredMetadata{"neutral_position_mm", "sync_position_mm",
                                                                  "end_position_mm"};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_TRACE_MDF4_HPP
