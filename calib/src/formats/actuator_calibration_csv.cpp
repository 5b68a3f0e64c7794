#include "amtcal/calib/formats/actuator_calibration_csv.hpp"

#include <array>
#include <charconv>
#include <map>
#include <optional>
#include <variant>

#include "amtcal/calib/formats/csv_text.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/tcu/actuator_calibration_ranges.hpp"

namespace amtcal::calib {
namespace {

// The format's rules, shared with cmake/generators/amtcal_calgen.py (keep both in step; the ctest
// CalibrationFile.GeneratorAgreesWithTheReaderOnEveryBadFile feeds both the same files and compares
// the messages). The field list, ranges and cross-value rules are not written here: both take them
// from tcu/calibration/schema.toml (tcu::kActuatorFields, tcu::kActuatorConstraints).
constexpr std::string_view kSchema = "# amtcal-calibration 1";
constexpr std::array<const char*, 4> kMeta{"name", "source", "created", "tool_version"};
constexpr std::array<const char*, 3> kHeader{"parameter", "value", "unit"};
constexpr std::array<const char*, tcu::kFuzzyInputSets> kInputSets{"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};
constexpr std::array<const char*, tcu::kFuzzyOutputSets> kOutputSets{"NB", "NM", "NS", "NZ", "PZ", "PS", "PM", "PB"};
constexpr std::array<const char*, 2> kRuleBlocks{"asmc.fuzzy.rules.dw_code", "asmc.fuzzy.rules.dlambda_code"};
/// Where field i (tcu::kActuatorFields order) lives: a float or a bool.
struct Slot {
  float* f = nullptr;
  bool* b = nullptr;
};

Slot slot(tcu::ActuatorCalibration& c, std::size_t i) {
  const tcu::ActuatorField& fd = tcu::kActuatorFields[i];
  if (fd.type == tcu::CalibrationValueType::Bool) return {nullptr, &fd.bool_access.get(c)};
  return {&fd.float_access.get(c), nullptr};
}

std::vector<CalibrationField> make_fields() {
  std::vector<CalibrationField> v;
  for (const tcu::ActuatorField& f : tcu::kActuatorFields) {
    v.push_back({f.name, f.unit, f.min, f.max, f.type == tcu::CalibrationValueType::Bool});
  }
  return v;
}

/// Shortest text that reads back to the same float (std::to_chars: fixed or scientific,
/// whichever is shorter).
std::string float_text(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}
  [[noreturn]] void fail(int line, int column, const std::string& field, const std::string& reason) const {
    throw InputError(name_, line, column, field, reason);
  }

 private:
  std::string name_;
};

template <std::size_t N>
int index_of(const std::array<const char*, N>& a, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i) {
    if (s == a[i]) return static_cast<int>(i);
  }
  return -1;
}

template <std::size_t N>
std::string joined(const std::array<const char*, N>& a) {
  std::string s;
  for (const char* x : a) s += std::string(s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

const std::vector<CalibrationField>& actuator_calibration_fields() {
  static const std::vector<CalibrationField> fields = make_fields();
  return fields;
}

ActuatorCalibrationFile parse_actuator_calibration_csv(const std::string& text, const std::string& name) {
  const Reader r(name);
  const std::vector<CalibrationField>& fields = actuator_calibration_fields();
  std::map<std::string, std::size_t, std::less<>> field_index;
  for (std::size_t i = 0; i < fields.size(); ++i) field_index[fields[i].name] = i;

  ActuatorCalibrationFile out;
  std::map<std::string, std::pair<std::string, int>> meta;  // key -> (value, line)
  std::vector<int> seen_line(fields.size(), 0);
  std::array<int, kRuleBlocks.size()> block_line{0, 0};
  bool schema_seen = false, header_seen = false;
  require_utf8(text, name);
  const std::vector<CsvLine> lines = csv_lines(text);
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const CsvLine& l = lines[li];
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
      if (index_of(kMeta, key) < 0)
        r.fail(l.number, 0, key, "unknown metadata key (known: name, source, created, tool_version)");
      if (meta.count(key) != 0) {
        r.fail(l.number, 0, key, "duplicate metadata key (first on line " + std::to_string(meta[key].second) + ")");
      }
      meta[key] = {m->value, l.number};
      continue;
    }
    const std::vector<CsvField> f = split_csv_fields(l.text);
    if (!header_seen) {
      for (std::size_t i = 0; i < kHeader.size(); ++i) {
        const std::string got = i < f.size() ? std::string(f[i].text) : "end of line";
        if (got != kHeader[i]) {
          r.fail(l.number, i < f.size() ? f[i].column : 0, kHeader[i],
                 "header column " + std::to_string(i + 1) + " must be '" + kHeader[i] + "', found '" + got + "'");
        }
      }
      if (f.size() != kHeader.size())
        r.fail(l.number, f[kHeader.size()].column, "", "the header has exactly 3 columns");
      header_seen = true;
      continue;
    }
    const std::string key(f[0].text);
    const int block = index_of(kRuleBlocks, key);
    if (block >= 0) {
      // A 7x7 rule block: this line names the s_dot columns, the next 7 lines are the s rows.
      if (block_line[static_cast<std::size_t>(block)] != 0) {
        r.fail(
            l.number, 1, key,
            "duplicate rule table (first on line " + std::to_string(block_line[static_cast<std::size_t>(block)]) + ")");
      }
      block_line[static_cast<std::size_t>(block)] = l.number;
      if (f.size() != kInputSets.size() + 1) {
        r.fail(l.number, 0, key, "rule table header needs 8 fields: name, then s_dot sets " + joined(kInputSets));
      }
      for (std::size_t j = 0; j < kInputSets.size(); ++j) {
        if (f[j + 1].text != kInputSets[j]) {
          r.fail(l.number, f[j + 1].column, key,
                 "column " + std::to_string(j + 2) + " must be '" + kInputSets[j] + "', found '" +
                     std::string(f[j + 1].text) + "'");
        }
      }
      for (std::size_t i = 0; i < kInputSets.size(); ++i) {
        ++li;
        if (li >= lines.size() || trim_blanks(lines[li].text).empty() || trim_blanks(lines[li].text).front() == '#') {
          const int at = li < lines.size() ? lines[li].number : lines.back().number;
          r.fail(at, 0, key,
                 "rule table row " + std::string(kInputSets[i]) + " missing (7 rows s = " + joined(kInputSets) + ")");
        }
        const CsvLine& rl = lines[li];
        const std::vector<CsvField> rf = split_csv_fields(rl.text);
        if (rf[0].text != kInputSets[i]) {
          r.fail(rl.number, rf[0].column, key,
                 "row " + std::to_string(i + 1) + " must start with '" + kInputSets[i] + "', found '" +
                     std::string(rf[0].text) + "'");
        }
        if (rf.size() != kInputSets.size() + 1) {
          r.fail(rl.number, 0, key,
                 "row " + std::string(kInputSets[i]) + " has " + std::to_string(rf.size()) +
                     " fields, needs 8 (s set, then 7 output sets)");
        }
        for (std::size_t j = 0; j < kInputSets.size(); ++j) {
          const int code = index_of(kOutputSets, rf[j + 1].text);
          if (code < 0) {
            r.fail(rl.number, rf[j + 1].column, key,
                   "'" + std::string(rf[j + 1].text) + "' is not an output set (" + joined(kOutputSets) + ")");
          }
          auto& table =
              block == 0 ? out.calibration.asmc.fuzzy.rules.dw_code : out.calibration.asmc.fuzzy.rules.dlambda_code;
          table[i][j] = static_cast<std::uint8_t>(code);
        }
      }
      continue;
    }
    const auto it = field_index.find(key);
    if (it == field_index.end()) r.fail(l.number, f[0].column, key, "unknown parameter");
    const std::size_t idx = it->second;
    const CalibrationField& fd = fields[idx];
    if (seen_line[idx] != 0) {
      r.fail(l.number, f[0].column, key, "duplicate parameter (first on line " + std::to_string(seen_line[idx]) + ")");
    }
    seen_line[idx] = l.number;
    if (f.size() != 3) {
      r.fail(l.number, 0, key, "row has " + std::to_string(f.size()) + " fields, needs 3 (parameter, value, unit)");
    }
    if (f[2].text != fd.unit) {
      r.fail(l.number, f[2].column, key, "unit must be '" + fd.unit + "', found '" + std::string(f[2].text) + "'");
    }
    const Slot sl = slot(out.calibration, idx);
    if (fd.is_bool) {
      if (f[1].text != "true" && f[1].text != "false") {
        r.fail(l.number, f[1].column, key, "'" + std::string(f[1].text) + "' is not true or false");
      }
      *sl.b = f[1].text == "true";
      continue;
    }
    auto v = parse_finite_double(f[1].text);
    if (auto* why = std::get_if<std::string>(&v)) r.fail(l.number, f[1].column, key, *why);
    const float x = static_cast<float>(std::get<double>(v));
    if (!(x >= fd.min && x <= fd.max)) {
      r.fail(l.number, f[1].column, key,
             std::string(f[1].text) + " is out of range (allowed " + float_text(fd.min) + " .. " + float_text(fd.max) +
                 ")");
    }
    *sl.f = x;
  }
  if (!schema_seen) r.fail(0, 0, "", "empty file, expected '" + std::string(kSchema) + "'");
  for (const char* k : kMeta) {
    if (meta.count(k) == 0) r.fail(0, 0, k, "required metadata key missing");
  }
  if (!header_seen) r.fail(0, 0, "", "no header row");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (seen_line[i] == 0) r.fail(0, 0, fields[i].name, "required parameter missing");
  }
  for (std::size_t b = 0; b < kRuleBlocks.size(); ++b) {
    if (block_line[b] == 0) r.fail(0, 0, kRuleBlocks[b], "rule table missing");
  }
  // Rules between values (the schema's constraints, the ones actuator_calibration_valid() checks).
  for (const tcu::ActuatorConstraint& k : tcu::kActuatorConstraints) {
    if (!tcu::actuator_constraint_holds(out.calibration, k)) {
      r.fail(seen_line[k.field], 0, fields[k.field].name, k.message);
    }
  }
  out.metadata =
      CalibrationMetadata{meta["name"].first, meta["source"].first, meta["created"].first, meta["tool_version"].first};
  return out;
}

ActuatorCalibrationFile read_actuator_calibration_csv(const std::filesystem::path& path) {
  return parse_actuator_calibration_csv(read_input_file(path), path.string());
}

std::string format_actuator_calibration_csv(const ActuatorCalibrationFile& file) {
  tcu::ActuatorCalibration c = file.calibration;
  std::string s;
  s += std::string(kSchema) + "\n";
  s += "# name=" + file.metadata.name + "\n";
  s += "# source=" + file.metadata.source + "\n";
  s += "# created=" + file.metadata.created + "\n";
  s += "# tool_version=" + file.metadata.tool_version + "\n";
  s += "# Every field of tcu::ActuatorCalibration (docs/TUNING.md, docs/TCU_CONTROL.md for the meaning).\n";
  s += "parameter,value,unit\n";
  const std::vector<CalibrationField>& fields = actuator_calibration_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Slot sl = slot(c, i);
    const std::string v = fields[i].is_bool ? (*sl.b ? "true" : "false") : float_text(*sl.f);
    s += fields[i].name + "," + v + "," + fields[i].unit + "\n";
  }
  for (std::size_t b = 0; b < kRuleBlocks.size(); ++b) {
    s += "# fuzzy rules (eq. 3.13-3.15): rows s, columns s_dot, cells the output set (" + joined(kOutputSets) + ")\n";
    s += kRuleBlocks[b];
    for (const char* in : kInputSets) s += std::string(",") + in;
    s += "\n";
    const auto& t = b == 0 ? c.asmc.fuzzy.rules.dw_code : c.asmc.fuzzy.rules.dlambda_code;
    for (std::size_t i = 0; i < kInputSets.size(); ++i) {
      s += kInputSets[i];
      for (std::size_t j = 0; j < kInputSets.size(); ++j) s += std::string(",") + kOutputSets[t[i][j]];
      s += "\n";
    }
  }
  return s;
}

bool same_calibration(const tcu::ActuatorCalibration& a, const tcu::ActuatorCalibration& b) {
  tcu::ActuatorCalibration x = a, y = b;
  for (std::size_t i = 0; i < actuator_calibration_fields().size(); ++i) {
    const Slot sx = slot(x, i), sy = slot(y, i);
    if (sx.f != nullptr ? (*sx.f != *sy.f) : (*sx.b != *sy.b)) return false;
  }
  for (std::size_t i = 0; i < tcu::kFuzzyInputSets; ++i) {
    for (std::size_t j = 0; j < tcu::kFuzzyInputSets; ++j) {
      if (x.asmc.fuzzy.rules.dw_code[i][j] != y.asmc.fuzzy.rules.dw_code[i][j] ||
          x.asmc.fuzzy.rules.dlambda_code[i][j] != y.asmc.fuzzy.rules.dlambda_code[i][j]) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace amtcal::calib
