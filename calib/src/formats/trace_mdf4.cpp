#include "amtcal/calib/formats/trace_mdf4.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/mdf4_writer.hpp"

namespace amtcal::calib {
namespace {

// Samples on the 1 ms grid within this are taken as they are, not interpolated.
constexpr double kOnGridTolerance_s = 1e-6;
// A day on the 1 ms grid: a longer span is a bad time channel, not a gear shift.
constexpr double kMaxGridSamples = 86400e3;

/// The spellings a measurement tool may use for a trace column's unit; the first is the trace
/// format's own (kShiftTraceColumns).
std::vector<std::string> unit_spellings(const std::string& unit) {
  static const std::map<std::string, std::vector<std::string>> kAliases{
      {"1/min", {"1/min", "rpm", "min^-1"}},
      {"m/s²", {"m/s²", "m/s^2", "m/s2"}},
      {"N·m", {"N·m", "Nm", "N*m", "N.m"}},
      {"0/1", {"0/1", "", "-"}},
  };
  const auto it = kAliases.find(unit);
  return it == kAliases.end() ? std::vector<std::string>{unit} : it->second;
}

const ShiftTraceColumn* column_spec(const std::string& name) {
  for (const ShiftTraceColumn& c : kShiftTraceColumns) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

struct Selected {
  const ChannelMapping* mapping;
  const mdf4::ChannelGroup* group;
  const mdf4::Channel* channel;
};

void check_time(const std::string& file, const Selected& s) {
  const std::vector<double>& t = s.group->master.values;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
      throw InputError(file, 0, 0, s.channel->name,
                       "time master '" + s.group->master.name + "' does not increase strictly at sample " +
                           std::to_string(i) + " (non-monotone time)");
    }
  }
  for (std::size_t i = 0; i < s.channel->values.size(); ++i) {
    if (!std::isfinite(s.channel->values[i])) {
      throw InputError(file, 0, 0, s.channel->name, "value at sample " + std::to_string(i) + " is not finite");
    }
  }
}

bool on_grid(const std::vector<double>& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::fabs(t[i] - (t[0] + static_cast<double>(i) * kTraceSamplePeriod_s)) > kOnGridTolerance_s) return false;
  }
  return true;
}

/// Linear interpolation of (t, v) at the increasing times `grid` (all within t's span).
std::vector<double> interpolate(const std::vector<double>& t, const std::vector<double>& v,
                                const std::vector<double>& grid) {
  std::vector<double> out;
  out.reserve(grid.size());
  std::size_t j = 0;
  for (const double g : grid) {
    while (j + 1 < t.size() && t[j + 1] <= g) ++j;
    if (t[j] == g || j + 1 == t.size()) {
      out.push_back(v[j]);
    } else {
      const double w = (g - t[j]) / (t[j + 1] - t[j]);
      out.push_back(v[j] + w * (v[j + 1] - v[j]));
    }
  }
  return out;
}

}  // namespace

bool is_mdf4_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".mf4" || ext == ".mdf";
}

std::string format_trace_mdf4(const ShiftTrace& trace, const EvaluationSettings& settings,
                              const std::vector<ExtraColumn>& extra) {
  const std::vector<TraceOutputColumn> cols = trace_output_columns(trace, extra);
  mdf4::OutputMeasurement m;
  m.header_text = kTraceFormatTag;
  m.properties = trace_metadata(settings);
  m.time_s = &trace.time_s;
  for (std::size_t k = 1; k < cols.size(); ++k) {  // cols[0] is time_s, the master channel
    const bool own = column_spec(cols[k].name) != nullptr;
    m.channels.push_back({cols[k].name, cols[k].unit,
                          own ? "trace column, docs/TRACE_FORMAT.md" : "SiL signal, docs/SCENARIOS.md",
                          cols[k].values});
  }
  return mdf4::format_mdf4(m);
}

std::vector<ChannelMapping> default_channel_mapping() {
  std::vector<ChannelMapping> out;
  for (const ShiftTraceColumn& c : kShiftTraceColumns) {
    if (c.member == &ShiftTrace::time_s) continue;
    out.push_back({c.name, c.name, unit_spellings(c.unit), c.required});
  }
  return out;
}

std::vector<ChannelMapping> read_channel_mapping(const std::filesystem::path& path) {
  ConfigFile file = ConfigFile::load(path);
  ConfigTable& root = file.root();
  ConfigTable columns = root.table("columns");
  std::vector<ChannelMapping> out;
  for (const ShiftTraceColumn& c : kShiftTraceColumns) {
    if (c.member == &ShiftTrace::time_s || !columns.has(c.name)) continue;
    ConfigTable entry = columns.table(c.name);
    ChannelMapping m;
    m.column = c.name;
    m.channel = entry.string("channel");
    const std::string unit = entry.string("unit");
    const std::vector<std::string> spellings = unit_spellings(c.unit);
    if (std::find(spellings.begin(), spellings.end(), unit) == spellings.end()) {
      std::string allowed;
      for (const std::string& s : spellings) allowed += (allowed.empty() ? "'" : ", '") + s + "'";
      entry.fail("unit", "'" + unit + "' is not the unit of " + c.name + " (" + allowed + ")");
    }
    m.units = {unit};
    entry.finish();
    out.push_back(std::move(m));
  }
  columns.finish();
  root.finish();
  return out;
}

TraceFile trace_from_mdf4(const mdf4::Measurement& m, const std::string& file,
                          const std::vector<ChannelMapping>& mapping) {
  TraceFile out;
  out.name = file;
  std::vector<Selected> selected;
  for (const ChannelMapping& map : mapping) {
    Selected found{&map, nullptr, nullptr};
    for (const mdf4::ChannelGroup& g : m.groups) {
      for (const mdf4::Channel& ch : g.channels) {
        if (ch.name != map.channel) continue;
        if (found.channel != nullptr) {
          throw InputError(file, 0, 0, map.channel,
                           "channel name found in more than one place (mapped to " + map.column +
                               "); the reader cannot tell which is meant");
        }
        found = {&map, &g, &ch};
      }
    }
    if (found.channel == nullptr) {
      if (!map.required) continue;
      throw InputError(file, 0, 0, map.channel, "channel not in the file (mapped to " + map.column + ")");
    }
    if (!found.channel->unsupported.empty())
      throw mdf4::Mdf4Error(found.channel->unsupported + " (channel " + map.channel + ")");
    if (!found.group->master.unsupported.empty()) {
      throw mdf4::Mdf4Error(found.group->master.unsupported + " (time of channel " + map.channel + ")");
    }
    if (std::find(map.units.begin(), map.units.end(), found.channel->unit) == map.units.end()) {
      throw InputError(file, 0, 0, map.channel,
                       "unit '" + found.channel->unit + "' found, '" + map.units.front() + "' expected (mapped to " +
                           map.column + ")");
    }
    check_time(file, found);
    selected.push_back(found);
  }
  for (const ShiftTraceColumn& c : kShiftTraceColumns) {
    if (!c.required || c.member == &ShiftTrace::time_s) continue;
    const bool have =
        std::any_of(selected.begin(), selected.end(), [&](const Selected& s) { return s.mapping->column == c.name; });
    if (!have) throw InputError(file, 0, 0, c.name, "required column has no channel in the mapping");
  }
  if (selected.empty()) throw InputError(file, 0, 0, "", "no channel selected");
  const bool one_group = std::all_of(selected.begin(), selected.end(),
                                     [&](const Selected& s) { return s.group == selected.front().group; });
  const std::vector<double>& t0 = selected.front().group->master.values;
  if (one_group && on_grid(t0)) {
    out.trace.time_s = t0;
    for (const Selected& s : selected) out.trace.*(column_spec(s.mapping->column)->member) = s.channel->values;
  } else {
    // The common span of the selected channels, on a 1 ms grid from its start.
    double begin = -INFINITY, end = INFINITY;
    for (const Selected& s : selected) {
      const std::vector<double>& t = s.group->master.values;
      if (t.empty()) throw InputError(file, 0, 0, s.channel->name, "channel has no samples");
      begin = std::max(begin, t.front());
      end = std::min(end, t.back());
    }
    if (!(end > begin)) throw InputError(file, 0, 0, "", "the selected channels' time spans do not overlap");
    const double steps = std::floor((end - begin) / kTraceSamplePeriod_s + 1e-9);
    if (!(steps < kMaxGridSamples)) {
      throw InputError(file, 0, 0, "",
                       "the selected channels span " + std::to_string(end - begin) +
                           " s, more than the evaluator reads on a 1 ms grid");
    }
    const auto n = static_cast<std::size_t>(steps) + 1;
    for (std::size_t k = 0; k < n; ++k) {
      out.trace.time_s.push_back(std::min(end, begin + static_cast<double>(k) * kTraceSamplePeriod_s));
    }
    for (const Selected& s : selected) {
      out.trace.*(column_spec(s.mapping->column)->member) =
          interpolate(s.group->master.values, s.channel->values, out.trace.time_s);
    }
  }
  if (out.trace.size() < 3) throw InputError(file, 0, 0, "", "a trace needs at least 3 samples");
  for (const auto& [key, value] : m.properties) {
    if (!is_trace_metadata_key(key)) continue;  // other tools' properties (author, project, ...)
    if (!out.metadata_keys.insert(key).second) {
      throw InputError(file, 0, 0, key, "duplicate key in the header's common_properties");
    }
    apply_trace_metadata(file, 0, key, value, out.settings);
  }
  return out;
}

TraceFile read_trace_mdf4(const std::filesystem::path& path, const std::vector<ChannelMapping>& mapping) {
  return trace_from_mdf4(mdf4::read_mdf4(path), path.string(), mapping);
}

TraceFile read_trace_file(const std::filesystem::path& path, const std::string& mapping_path) {
  if (!is_mdf4_path(path)) {
    if (!mapping_path.empty()) throw InputError(mapping_path, 0, 0, "--mapping", "only for MDF4 traces (.mf4)");
    return read_trace_csv(path);
  }
  return read_trace_mdf4(path, mapping_path.empty() ? default_channel_mapping() : read_channel_mapping(mapping_path));
}

}  // namespace amtcal::calib
