#include "amtcal/calib/formats/trace_csv.hpp"

#include <array>
#include <map>
#include <stdexcept>
#include <variant>

#include "amtcal/calib/formats/csv_text.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"

namespace amtcal::calib {
namespace {

using Column = std::vector<double> ShiftTrace::*;

constexpr const char* kFactorKey = "output_speed_to_road_m_rad";
constexpr const char* kEvaluateFromKey = "evaluate_from_s";
constexpr const char* kDogContactKey = "dog_contact_position_mm";

// Metadata lines "# key=value" set evaluation settings. Positions may be any number; the
// tolerances and speed thresholds are magnitudes, so they must be positive.
using SettingField = double EvaluationSettings::*;
struct MetadataField {
  SettingField member;
  bool positive;
};
const std::map<std::string, MetadataField, std::less<>>& metadata_fields() {
  static const std::map<std::string, MetadataField, std::less<>> fields{
      {"neutral_position_mm", {&EvaluationSettings::neutral_position_mm, false}},
      {"sync_position_mm", {&EvaluationSettings::sync_position_mm, false}},
      {"end_position_mm", {&EvaluationSettings::end_position_mm, false}},
      {"leave_neutral_tolerance_mm", {&EvaluationSettings::leave_neutral_tolerance_mm, true}},
      {"end_tolerance_mm", {&EvaluationSettings::end_tolerance_mm, true}},
      {"synchronized_speed_rad_s", {&EvaluationSettings::synchronized_speed_rad_s, true}},
      {"max_dw_at_engagement_rad_s", {&EvaluationSettings::max_dw_at_engagement_rad_s, true}},
  };
  return fields;
}

double number_or_throw(const std::string& file, int line, int column, const std::string& field, std::string_view text) {
  auto parsed = parse_finite_double(text);
  if (auto* why = std::get_if<std::string>(&parsed)) throw InputError(file, line, column, field, *why);
  return std::get<double>(parsed);
}

/// Line of each metadata key read so far: a key given twice is an error, not an override.
using SeenKeys = std::map<std::string, int, std::less<>>;

void read_metadata(const std::string& file, int line_no, std::string_view body, TraceFile& out, SeenKeys& seen) {
  const std::size_t eq = body.find('=');
  if (eq == std::string_view::npos) return;  // a free comment
  const std::string key(trim_blanks(body.substr(0, eq)));
  if (const auto first = seen.find(key); first != seen.end()) {
    throw InputError(file, line_no, 0, key,
                     "duplicate metadata key (first on line " + std::to_string(first->second) + ")");
  }
  seen.emplace(key, line_no);
  apply_trace_metadata(file, line_no, key, trim_blanks(body.substr(eq + 1)), out.settings);
  out.metadata_keys.insert(key);
}

}  // namespace

bool is_trace_metadata_key(std::string_view key) {
  return key == kFactorKey || key == kEvaluateFromKey || key == kDogContactKey || key == "k_sign" ||
         metadata_fields().count(key) != 0;
}

void apply_trace_metadata(const std::string& file, int line_no, const std::string& key, std::string_view value,
                          EvaluationSettings& settings) {
  if (key == kFactorKey) {
    const double f = number_or_throw(file, line_no, 0, key, value);
    if (!(f > 0.0)) throw InputError(file, line_no, 0, key, "must be positive (r_wheel / i_final in m/rad)");
    settings.output_speed_to_road_m_rad = f;
    return;
  }
  if (key == kEvaluateFromKey) {
    settings.evaluate_from_s = number_or_throw(file, line_no, 0, key, value);
    return;
  }
  if (key == kDogContactKey) {
    settings.dog_contact_position_mm = number_or_throw(file, line_no, 0, key, value);
    return;
  }
  if (key == "k_sign") {
    const double k = number_or_throw(file, line_no, 0, key, value);
    if (k != 1.0 && k != -1.0) throw InputError(file, line_no, 0, key, "must be -1 (upshift) or +1 (downshift)");
    settings.k_sign = static_cast<int>(k);
    return;
  }
  const auto& fields = metadata_fields();
  const auto it = fields.find(key);
  if (it == fields.end()) {
    std::string known = std::string("k_sign, ") + kFactorKey + ", " + kEvaluateFromKey + ", " + kDogContactKey;
    for (const auto& [name, field] : fields) known += ", " + name;
    throw InputError(file, line_no, 0, key, "unknown metadata key (known: " + known + ")");
  }
  const double v = number_or_throw(file, line_no, 0, key, value);
  if (it->second.positive && !(v > 0.0)) throw InputError(file, line_no, 0, key, "must be positive");
  settings.*(it->second.member) = v;
}

std::vector<std::pair<std::string, std::string>> trace_metadata(const EvaluationSettings& settings) {
  std::vector<std::pair<std::string, std::string>> m;
  for (const auto& [key, field] : metadata_fields()) m.emplace_back(key, format_double_exact(settings.*(field.member)));
  if (settings.k_sign) m.emplace_back("k_sign", std::to_string(*settings.k_sign));
  if (settings.output_speed_to_road_m_rad) {
    m.emplace_back(kFactorKey, format_double_exact(*settings.output_speed_to_road_m_rad));
  }
  if (settings.evaluate_from_s) m.emplace_back(kEvaluateFromKey, format_double_exact(*settings.evaluate_from_s));
  if (settings.dog_contact_position_mm) {
    m.emplace_back(kDogContactKey, format_double_exact(*settings.dog_contact_position_mm));
  }
  return m;
}

std::vector<TraceOutputColumn> trace_output_columns(const ShiftTrace& trace, const std::vector<ExtraColumn>& extra) {
  std::vector<TraceOutputColumn> cols;
  for (const ShiftTraceColumn& spec : kShiftTraceColumns) {
    const std::vector<double>& c = trace.*(spec.member);
    if (!spec.required && c.empty()) continue;
    cols.push_back({spec.name, spec.unit, &c});
  }
  for (const ExtraColumn& e : extra) {
    for (const ShiftTraceColumn& spec : kShiftTraceColumns) {
      if (e.name == spec.name) throw std::invalid_argument("extra column " + e.name + " clashes with a trace column");
    }
    if (e.values == nullptr || e.values->size() != trace.size()) {
      throw std::invalid_argument("extra column " + e.name + " does not have one value per sample");
    }
    cols.push_back({e.name, e.unit, e.values});
  }
  return cols;
}

TraceFile parse_trace_csv(const std::string& text, const std::string& name) {
  if (trim_blanks(text).find_first_not_of("\r\n") == std::string_view::npos) {
    throw InputError(name, 0, 0, "", "empty file, expected a CSV trace with a header row");
  }
  TraceFile out;
  out.name = name;
  std::vector<Column> column_of_field;  // per CSV column: where it goes (nullptr: ignored column)
  std::vector<std::string> field_names;
  bool have_header = false;
  SeenKeys metadata_lines;
  for (const CsvLine& l : csv_lines(text)) {
    const std::string_view line = l.text;
    const int line_no = l.number;
    if (trim_blanks(line).empty()) continue;
    if (trim_blanks(line).front() == '#') {
      read_metadata(name, line_no, trim_blanks(line).substr(1), out, metadata_lines);
      continue;
    }
    const std::vector<CsvField> fields = split_csv_fields(line);
    if (!have_header) {
      std::map<std::string, int, std::less<>> seen;
      for (const CsvField& f : fields) {
        const std::string col(f.text);
        if (col.empty()) throw InputError(name, line_no, f.column, "", "empty column name in the header");
        if (seen.count(col) != 0) throw InputError(name, line_no, f.column, col, "duplicate column");
        seen[col] = f.column;
        Column member = nullptr;
        for (const ShiftTraceColumn& spec : kShiftTraceColumns) {
          if (col == spec.name) member = spec.member;
        }
        column_of_field.push_back(member);
        field_names.push_back(col);
      }
      for (const ShiftTraceColumn& spec : kShiftTraceColumns) {
        if (spec.required && seen.count(spec.name) == 0) {
          throw InputError(name, line_no, 0, spec.name, "required column missing from the header");
        }
      }
      if (seen.count("seat_accel_m_s2") == 0 && seen.count("output_shaft_speed_rpm") == 0) {
        throw InputError(name, line_no, 0, "seat_accel_m_s2",
                         "required column missing from the header (or output_shaft_speed_rpm for the output-speed "
                         "acceleration source)");
      }
      out.header_line = line_no;
      have_header = true;
      continue;
    }
    if (fields.size() != column_of_field.size()) {
      throw InputError(name, line_no, 0, "",
                       "row has " + std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(column_of_field.size()));
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (column_of_field[k] == nullptr) continue;
      const double v = number_or_throw(name, line_no, fields[k].column, field_names[k], fields[k].text);
      std::vector<double>& col = out.trace.*(column_of_field[k]);
      if (column_of_field[k] == &ShiftTrace::time_s && !col.empty() && !(v > col.back())) {
        throw InputError(name, line_no, fields[k].column, field_names[k],
                         "time must increase strictly from row to row");
      }
      col.push_back(v);
    }
  }
  if (!have_header) throw InputError(name, 0, 0, "", "no header row");
  if (out.trace.size() < 3) throw InputError(name, 0, 0, "", "a trace needs at least 3 rows of samples");
  return out;
}

void check_acceleration_source(const TraceFile& file) {
  const EvaluationSettings& s = file.settings;
  if (s.acceleration_source == AccelerationSource::Seat) {
    if (file.trace.seat_accel_m_s2.empty()) {
      throw InputError(file.name, file.header_line, 0, "seat_accel_m_s2",
                       "column missing from the header, needed by the seat acceleration source "
                       "(--acceleration output-speed uses output_shaft_speed_rpm instead)");
    }
    return;
  }
  if (file.trace.output_shaft_speed_rpm.empty()) {
    throw InputError(file.name, file.header_line, 0, "output_shaft_speed_rpm",
                     "column missing from the header, needed by the output-speed acceleration source");
  }
  if (!s.output_speed_to_road_m_rad) {
    throw InputError(file.name, 0, 0, kFactorKey,
                     std::string("metadata line '# ") + kFactorKey +
                         "=VALUE' (r_wheel / i_final, m/rad) missing, needed by the output-speed acceleration source");
  }
}

TraceFile read_trace_csv(const std::filesystem::path& path) {
  return parse_trace_csv(read_input_file(path), path.string());
}

std::string format_trace_csv(const ShiftTrace& trace, const EvaluationSettings& settings) {
  return format_trace_csv(trace, settings, {});
}

std::string format_trace_csv(const ShiftTrace& trace, const EvaluationSettings& settings,
                             const std::vector<ExtraColumn>& extra) {
  std::string s = std::string("# ") + kTraceFormatTag + "\n";
  for (const auto& [key, value] : trace_metadata(settings)) s += "# " + key + "=" + value + "\n";
  const std::vector<TraceOutputColumn> cols = trace_output_columns(trace, extra);
  for (std::size_t k = 0; k < cols.size(); ++k) s += (k == 0 ? "" : ",") + cols[k].name;
  s += '\n';
  for (std::size_t i = 0; i < trace.size(); ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k != 0) s += ',';
      s += format_double_exact((*cols[k].values)[i]);
    }
    s += '\n';
  }
  return s;
}

}  // namespace amtcal::calib
