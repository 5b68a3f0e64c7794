#include "amtcal/calib/formats/map_csv.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "amtcal/calib/formats/csv_text.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"

namespace amtcal::calib {
namespace {

// The format's rules, shared with cmake/generators/amtcal_mapgen.py (keep both in step; the
// ctest map_format_agreement feeds both the same files).
struct Range {
  double min, max;
};

constexpr std::string_view kSchema = "# amtcal-map 1";
constexpr std::array<const char*, 3> kModes{"comfort", "middle", "sport"};
constexpr const char* kX = "shift_speed_rpm";
constexpr const char* kY = "input_torque_Nm";
constexpr Range kXRange{0.0, 8000.0}, kYRange{-500.0, 500.0},
    kDurationRange{kMinTrajectoryDuration_ms, kMaxTrajectoryDuration_ms};
constexpr std::size_t kMaxBreakpoints = 16;

struct NamedRange {
  const char* name;
  Range range;
};
constexpr std::array<NamedRange, 6> kCriteria{{{"tsyn_ms", {0.0, 15000.0}},
                                               {"D_m_s3", {0.0, 1e4}},
                                               {"jpos_m_s3", {-1e5, 1e5}},
                                               {"apos_m_s2", {-100.0, 100.0}},
                                               {"jneg_m_s3", {-1e5, 1e5}},
                                               {"wear_J", {0.0, 1e5}}}};
struct KindName {
  const char* name;
  tcu::ShiftKind kind;
  int direction;
};
constexpr std::array<KindName, 4> kKinds{{{"power_upshift", tcu::ShiftKind::PowerUpshift, 1},
                                          {"overrun_upshift", tcu::ShiftKind::OverrunUpshift, 1},
                                          {"power_downshift", tcu::ShiftKind::PowerDownshift, -1},
                                          {"overrun_downshift", tcu::ShiftKind::OverrunDownshift, -1}}};
constexpr std::array<const char*, 9> kRequiredMeta{"name",          "gear_from", "gear_to", "shift_kind",  "x_axis",
                                                   "x_breakpoints", "source",    "created", "tool_version"};

std::string range_text(Range r) {
  return "allowed " + format_double_exact(r.min) + " .. " + format_double_exact(r.max);
}

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(int line, int column, const std::string& field, const std::string& reason) const {
    throw InputError(name_, line, column, field, reason);
  }

  double number(std::string_view text, int line, int column, const std::string& field, Range r) const {
    auto v = parse_finite_double(text);
    if (auto* why = std::get_if<std::string>(&v)) fail(line, column, field, *why);
    const double d = std::get<double>(v);
    if (d < r.min || d > r.max)
      fail(line, column, field, std::string(text) + " is out of range (" + range_text(r) + ")");
    return d;
  }

  std::vector<double> breakpoints(const std::string& key, const std::string& text, int line, Range r) const {
    std::vector<double> out;
    std::istringstream in(text);
    std::string part;
    while (in >> part) out.push_back(number(part, line, 0, key, r));
    if (out.size() < 2) fail(line, 0, key, "needs at least two breakpoints, has " + std::to_string(out.size()));
    if (out.size() > kMaxBreakpoints) fail(line, 0, key, "at most " + std::to_string(kMaxBreakpoints) + " breakpoints");
    for (std::size_t i = 1; i < out.size(); ++i) {
      if (!(out[i] > out[i - 1])) {
        fail(line, 0, key,
             "breakpoints must increase strictly (" + format_double_exact(out[i - 1]) + " then " +
                 format_double_exact(out[i]) + ")");
      }
    }
    return out;
  }

 private:
  std::string name_;
};

int gear_of(const std::string& v) { return (v.size() == 1 && v[0] >= '1' && v[0] <= '5') ? v[0] - '0' : 0; }

}  // namespace

TrajectoryCell& TrajectoryMapFile::at(tcu::DrivingMode mode, std::size_t iy, std::size_t ix) {
  return cells[(static_cast<std::size_t>(mode) * y_count() + iy) * x_count() + ix];
}
const TrajectoryCell& TrajectoryMapFile::at(tcu::DrivingMode mode, std::size_t iy, std::size_t ix) const {
  return cells[(static_cast<std::size_t>(mode) * y_count() + iy) * x_count() + ix];
}

TrajectoryMapFile parse_map_csv(const std::string& text, const std::string& name) {
  const Reader r(name);
  std::map<std::string, std::pair<std::string, int>> meta;  // key -> (value, line)
  std::optional<CsvLine> header;
  std::vector<CsvLine> rows;
  bool schema_seen = false;
  require_utf8(text, name);
  for (const CsvLine& l : csv_lines(text)) {
    const std::string_view s = trim_blanks(l.text);
    if (s.empty()) continue;
    if (!schema_seen) {
      if (s != kSchema)
        r.fail(l.number, 1, "", "missing schema line '" + std::string(kSchema) + "' (first non-empty line)");
      schema_seen = true;
      continue;
    }
    if (s.front() == '#') {
      const std::optional<MetadataComment> m = parse_metadata_comment(s);
      if (!m) continue;  // free comment
      const std::string& key = m->key;
      const bool known = std::find(kRequiredMeta.begin(), kRequiredMeta.end(), key) != kRequiredMeta.end() ||
                         key == "y_axis" || key == "y_breakpoints";
      if (!known) {
        std::string list;
        for (const char* k : kRequiredMeta) list += std::string(list.empty() ? "" : ", ") + k;
        r.fail(l.number, 0, key, "unknown metadata key (known: " + list + ", y_axis, y_breakpoints)");
      }
      if (meta.count(key) != 0) {
        r.fail(l.number, 0, key, "duplicate metadata key (first on line " + std::to_string(meta[key].second) + ")");
      }
      meta[key] = {m->value, l.number};
      continue;
    }
    if (!header) {
      header = l;
    } else {
      rows.push_back(l);
    }
  }
  if (!schema_seen) r.fail(0, 0, "", "empty file, expected '" + std::string(kSchema) + "'");
  for (const char* k : kRequiredMeta) {
    if (meta.count(k) == 0) r.fail(0, 0, k, "required metadata key missing");
  }
  if ((meta.count("y_axis") != 0) != (meta.count("y_breakpoints") != 0)) {
    r.fail(0, 0, meta.count("y_axis") != 0 ? "y_breakpoints" : "y_axis", "y_axis and y_breakpoints come together");
  }
  if (!header) r.fail(0, 0, "", "no header row");

  TrajectoryMapFile m;
  m.name = meta["name"].first;
  m.source = meta["source"].first;
  m.created = meta["created"].first;
  m.tool_version = meta["tool_version"].first;
  m.gear_from = gear_of(meta["gear_from"].first);
  if (m.gear_from == 0)
    r.fail(meta["gear_from"].second, 0, "gear_from", "'" + meta["gear_from"].first + "' is not one of: 1, 2, 3, 4, 5");
  m.gear_to = gear_of(meta["gear_to"].first);
  if (m.gear_to == 0)
    r.fail(meta["gear_to"].second, 0, "gear_to", "'" + meta["gear_to"].first + "' is not one of: 1, 2, 3, 4, 5");
  const auto kind =
      std::find_if(kKinds.begin(), kKinds.end(), [&](const KindName& k) { return meta["shift_kind"].first == k.name; });
  if (kind == kKinds.end()) {
    r.fail(meta["shift_kind"].second, 0, "shift_kind",
           "'" + meta["shift_kind"].first +
               "' is not one of: power_upshift, overrun_upshift, power_downshift, overrun_downshift");
  }
  if ((m.gear_to - m.gear_from) * kind->direction <= 0) {
    r.fail(meta["shift_kind"].second, 0, "shift_kind",
           std::string(kind->name) + " does not fit gear_from " + std::to_string(m.gear_from) + " -> gear_to " +
               std::to_string(m.gear_to));
  }
  m.kind = kind->kind;
  if (meta["x_axis"].first != kX)
    r.fail(meta["x_axis"].second, 0, "x_axis", "'" + meta["x_axis"].first + "' is not one of: " + kX);
  const bool has_y = meta.count("y_axis") != 0;
  if (has_y && meta["y_axis"].first != kY)
    r.fail(meta["y_axis"].second, 0, "y_axis", "'" + meta["y_axis"].first + "' is not one of: " + kY);
  m.x_shift_speed_rpm =
      r.breakpoints("x_breakpoints", meta["x_breakpoints"].first, meta["x_breakpoints"].second, kXRange);
  if (has_y)
    m.y_input_torque_Nm =
        r.breakpoints("y_breakpoints", meta["y_breakpoints"].first, meta["y_breakpoints"].second, kYRange);

  // Header: x [, y], mode, t1_ms, t2_ms, t3_ms, then criteria columns.
  const std::vector<CsvField> h = split_csv_fields(header->text);
  std::vector<std::string> lead{kX};
  if (has_y) lead.emplace_back(kY);
  for (const char* c : {"mode", "t1_ms", "t2_ms", "t3_ms"}) lead.emplace_back(c);
  for (std::size_t i = 0; i < lead.size(); ++i) {
    if (i >= h.size() || h[i].text != lead[i]) {
      r.fail(header->number, i < h.size() ? h[i].column : 0, lead[i],
             "header column " + std::to_string(i + 1) + " must be '" + lead[i] + "', found '" +
                 (i < h.size() ? std::string(h[i].text) : std::string("end of line")) + "'");
    }
  }
  std::vector<Range> criteria_ranges;
  for (std::size_t i = lead.size(); i < h.size(); ++i) {
    const auto c =
        std::find_if(kCriteria.begin(), kCriteria.end(), [&](const NamedRange& n) { return h[i].text == n.name; });
    if (c == kCriteria.end()) {
      r.fail(header->number, h[i].column, std::string(h[i].text),
             "unknown column (criteria columns: tsyn_ms, D_m_s3, jpos_m_s3, apos_m_s2, jneg_m_s3, wear_J)");
    }
    if (std::find(m.criteria_columns.begin(), m.criteria_columns.end(), c->name) != m.criteria_columns.end()) {
      r.fail(header->number, 0, "", "duplicate column in the header");
    }
    m.criteria_columns.emplace_back(c->name);
    criteria_ranges.push_back(c->range);
  }

  const std::size_t nx = m.x_count(), ny = m.y_count();
  m.cells.assign(kModes.size() * nx * ny, TrajectoryCell{});
  std::vector<bool> filled(m.cells.size(), false);
  for (const CsvLine& row : rows) {
    const std::vector<CsvField> f = split_csv_fields(row.text);
    if (f.size() != h.size()) {
      r.fail(row.number, 0, "",
             "row has " + std::to_string(f.size()) + " fields, the header has " + std::to_string(h.size()));
    }
    std::size_t k = 0;
    const double x = r.number(f[k].text, row.number, f[k].column, kX, kXRange);
    const auto ix_it = std::find(m.x_shift_speed_rpm.begin(), m.x_shift_speed_rpm.end(), x);
    if (ix_it == m.x_shift_speed_rpm.end())
      r.fail(row.number, f[k].column, kX, std::string(f[k].text) + " is not one of the x_breakpoints");
    ++k;
    std::size_t iy = 0;
    double y = 0.0;
    if (has_y) {
      y = r.number(f[k].text, row.number, f[k].column, kY, kYRange);
      const auto iy_it = std::find(m.y_input_torque_Nm.begin(), m.y_input_torque_Nm.end(), y);
      if (iy_it == m.y_input_torque_Nm.end())
        r.fail(row.number, f[k].column, kY, std::string(f[k].text) + " is not one of the y_breakpoints");
      iy = static_cast<std::size_t>(iy_it - m.y_input_torque_Nm.begin());
      ++k;
    }
    const auto mode_it = std::find(kModes.begin(), kModes.end(), f[k].text);
    if (mode_it == kModes.end())
      r.fail(row.number, f[k].column, "mode", "'" + std::string(f[k].text) + "' is not one of: comfort, middle, sport");
    const std::size_t mode = static_cast<std::size_t>(mode_it - kModes.begin());
    ++k;
    const std::size_t index = (mode * ny + iy) * nx + static_cast<std::size_t>(ix_it - m.x_shift_speed_rpm.begin());
    if (filled[index]) {
      r.fail(row.number, 1, "",
             "duplicate entry for " + std::string(kX) + " " + format_double_exact(x) +
                 (has_y ? ", " + std::string(kY) + " " + format_double_exact(y) : std::string()) + ", mode " +
                 kModes[mode]);
    }
    filled[index] = true;
    TrajectoryCell& cell = m.cells[index];
    cell.t1_ms = r.number(f[k].text, row.number, f[k].column, "t1_ms", kDurationRange), ++k;
    cell.t2_ms = r.number(f[k].text, row.number, f[k].column, "t2_ms", kDurationRange), ++k;
    cell.t3_ms = r.number(f[k].text, row.number, f[k].column, "t3_ms", kDurationRange), ++k;
    for (std::size_t c = 0; c < criteria_ranges.size(); ++c, ++k) {
      cell.criteria.push_back(r.number(f[k].text, row.number, f[k].column, m.criteria_columns[c], criteria_ranges[c]));
    }
  }
  const std::size_t count = static_cast<std::size_t>(std::count(filled.begin(), filled.end(), true));
  if (count != filled.size()) {
    const std::size_t miss = static_cast<std::size_t>(std::find(filled.begin(), filled.end(), false) - filled.begin());
    const std::size_t mode = miss / (nx * ny), iy = (miss / nx) % ny, ix = miss % nx;
    r.fail(0, 0, "",
           "table has " + std::to_string(count) + " entries, the axes need " + std::to_string(filled.size()) +
               " (first missing: " + kX + " " + format_double_exact(m.x_shift_speed_rpm[ix]) +
               (has_y ? ", " + std::string(kY) + " " + format_double_exact(m.y_input_torque_Nm[iy]) : std::string()) +
               ", mode " + kModes[mode] + ")");
  }
  return m;
}

TrajectoryMapFile read_map_csv(const std::filesystem::path& path) {
  return parse_map_csv(read_input_file(path), path.string());
}

namespace {
const char* kind_name(tcu::ShiftKind k) {
  for (const KindName& n : kKinds) {
    if (n.kind == k) return n.name;
  }
  return "none";
}
std::string join_numbers(const std::vector<double>& v, const char* sep) {
  std::string s;
  for (double d : v) s += (s.empty() ? "" : sep) + format_double_exact(d);
  return s;
}
}  // namespace

std::string format_map_csv(const TrajectoryMapFile& m) {
  std::string s = std::string(kSchema) + "\n";
  s += "# name=" + m.name + "\n# gear_from=" + std::to_string(m.gear_from) +
       "\n# gear_to=" + std::to_string(m.gear_to) + "\n# shift_kind=" + kind_name(m.kind) + "\n# x_axis=" + kX +
       "\n# x_breakpoints=" + join_numbers(m.x_shift_speed_rpm, " ") + "\n";
  if (!m.y_input_torque_Nm.empty())
    s += std::string("# y_axis=") + kY + "\n# y_breakpoints=" + join_numbers(m.y_input_torque_Nm, " ") + "\n";
  s += "# source=" + m.source + "\n# created=" + m.created + "\n# tool_version=" + m.tool_version + "\n";
  s += kX;
  if (!m.y_input_torque_Nm.empty()) s += std::string(",") + kY;
  s += ",mode,t1_ms,t2_ms,t3_ms";
  for (const std::string& c : m.criteria_columns) s += "," + c;
  s += "\n";
  for (std::size_t mode = 0; mode < kModes.size(); ++mode) {
    for (std::size_t iy = 0; iy < m.y_count(); ++iy) {
      for (std::size_t ix = 0; ix < m.x_count(); ++ix) {
        const TrajectoryCell& c = m.at(static_cast<tcu::DrivingMode>(mode), iy, ix);
        s += format_double_exact(m.x_shift_speed_rpm[ix]);
        if (!m.y_input_torque_Nm.empty()) s += "," + format_double_exact(m.y_input_torque_Nm[iy]);
        s += std::string(",") + kModes[mode] + "," + format_double_exact(c.t1_ms) + "," + format_double_exact(c.t2_ms) +
             "," + format_double_exact(c.t3_ms);
        for (double v : c.criteria) s += "," + format_double_exact(v);
        s += "\n";
      }
    }
  }
  return s;
}

std::string shift_kind_name(tcu::ShiftKind kind) { return kind_name(kind); }

std::string format_dcm(const std::vector<TrajectoryMapFile>& maps) {
  std::string s = "KONSERVIERUNG_FORMAT 2.0\n\n";
  for (const TrajectoryMapFile& m : maps) {
    // DCM strings have no escapes: a quote would end LANGNAME early and break the file.
    if (m.source.find_first_of("\"\n\r") != std::string::npos) {
      throw std::invalid_argument("map " + m.name + ": source \"" + m.source + "\" cannot be a DCM string");
    }
    for (std::size_t mode = 0; mode < kModes.size(); ++mode) {
      for (int t = 1; t <= 3; ++t) {
        const std::string label = m.name + "_" + kModes[mode] + "_t" + std::to_string(t) + "_ms";
        const auto value = [&](std::size_t iy, std::size_t ix) {
          const TrajectoryCell& c = m.at(static_cast<tcu::DrivingMode>(mode), iy, ix);
          return t == 1 ? c.t1_ms : (t == 2 ? c.t2_ms : c.t3_ms);
        };
        const std::string langname = "LANGNAME \"t" + std::to_string(t) + " " + kModes[mode] + ", " +
                                     std::to_string(m.gear_from) + "->" + std::to_string(m.gear_to) + " " +
                                     kind_name(m.kind) + " (" + m.source + ")\"\n";
        if (m.y_input_torque_Nm.empty()) {
          s += "KENNLINIE " + label + " " + std::to_string(m.x_count()) + "\n   " + langname +
               "   EINHEIT_X \"1/min\"\n   EINHEIT_W \"ms\"\n   ST/X   " + join_numbers(m.x_shift_speed_rpm, "   ") +
               "\n   WERT   ";
          std::vector<double> w;
          for (std::size_t ix = 0; ix < m.x_count(); ++ix) w.push_back(value(0, ix));
          s += join_numbers(w, "   ") + "\nEND\n\n";
        } else {
          s += "KENNFELD " + label + " " + std::to_string(m.x_count()) + " " + std::to_string(m.y_count()) + "\n   " +
               langname + "   EINHEIT_X \"1/min\"\n   EINHEIT_Y \"Nm\"\n   EINHEIT_W \"ms\"\n   ST/X   " +
               join_numbers(m.x_shift_speed_rpm, "   ") + "\n";
          for (std::size_t iy = 0; iy < m.y_count(); ++iy) {
            std::vector<double> w;
            for (std::size_t ix = 0; ix < m.x_count(); ++ix) w.push_back(value(iy, ix));
            s += "   ST/Y   " + format_double_exact(m.y_input_torque_Nm[iy]) + "\n   WERT   " + join_numbers(w, "   ") +
                 "\n";
          }
          s += "END\n\n";
        }
      }
    }
  }
  return s;
}

LoadedTrajectoryMaps::LoadedTrajectoryMaps(const std::vector<TrajectoryMapFile>& files) {
  storage_.resize(files.size());
  for (std::size_t k = 0; k < files.size(); ++k) {
    const TrajectoryMapFile& f = files[k];
    Storage& st = storage_[k];
    for (double x : f.x_shift_speed_rpm) st.x.push_back(static_cast<float>(x));
    if (f.y_input_torque_Nm.empty()) {
      st.y.push_back(0.0F);
    } else {
      for (double y : f.y_input_torque_Nm) st.y.push_back(static_cast<float>(y));
    }
    for (const TrajectoryCell& c : f.cells) {
      st.values.push_back({static_cast<float>(c.t1_ms), static_cast<float>(c.t2_ms), static_cast<float>(c.t3_ms)});
    }
    maps_.push_back(tcu::TrajectoryMap{static_cast<tcu::Gear>(f.gear_from), static_cast<tcu::Gear>(f.gear_to), f.kind,
                                       static_cast<std::uint32_t>(st.x.size()), st.x.data(),
                                       static_cast<std::uint32_t>(st.y.size()), st.y.data(), st.values.data()});
  }
  set_ = tcu::TrajectoryMapSet{maps_.empty() ? nullptr : maps_.data(), static_cast<std::uint32_t>(maps_.size())};
}

}  // namespace amtcal::calib
