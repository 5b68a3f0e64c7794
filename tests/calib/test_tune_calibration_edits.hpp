// Single edits of a good calibration file and the error each must give (the C++ reader and the
// build-time generator cmake/generators/amtcal_calgen.py both). Line numbers follow the layout
// format_actuator_calibration_csv writes: 5 metadata lines and a comment, the header on line 7,
// then one row per field in actuator_calibration_fields() order (line 8 + index), then the two
// rule tables (a comment, the header, 7 rows each).
#ifndef AMTCAL_TESTS_CALIB_CALIBRATION_FILE_EDITS_HPP
#define AMTCAL_TESTS_CALIB_CALIBRATION_FILE_EDITS_HPP

#include <string>
#include <vector>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"

namespace amtcal::test {

struct CalibrationEdit {
  std::string label;
  std::string find;  ///< empty: replace the whole text
  std::string replace;
  std::string expected;  ///< the error message
};

inline std::string apply_edit(const std::string& good, const CalibrationEdit& e) {
  if (e.find.empty()) return e.replace;
  std::string s = good;
  const std::size_t at = s.find(e.find);
  if (at == std::string::npos) return good;
  return s.replace(at, e.find.size(), e.replace);
}

inline int line_of(const std::string& field) {
  const auto& f = calib::actuator_calibration_fields();
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i].name == field) return 8 + static_cast<int>(i);
  }
  return -1;
}

inline std::string at(const std::string& field, int column = 0) {
  return "cal.csv:" + std::to_string(line_of(field)) + (column > 0 ? ":" + std::to_string(column) : "") + ": ";
}

inline std::vector<CalibrationEdit> calibration_file_edits() {
  const int rules_dw_line = line_of("use_pi_baseline") + 2;  // comment, then the dw header
  const std::string c2 = "asmc.fsmpc.c2";
  return {
      {"empty file", "", "", "cal.csv: empty file, expected '# amtcal-calibration 1'"},
      {"blank file", "", "\n  \n", "cal.csv: empty file, expected '# amtcal-calibration 1'"},
      {"wrong schema", "# amtcal-calibration 1\n", "# amtcal-calibration 2\n",
       "cal.csv:1:1: missing schema line '# amtcal-calibration 1' (first non-empty line)"},
      {"unknown metadata key",
       "# name=", "# nmae=", "cal.csv:2: nmae: unknown metadata key (known: name, source, created, tool_version)"},
      {"missing metadata key", "# created=2026-12-12T12:00:00Z\n", "",
       "cal.csv: created: required metadata key missing"},
      {"duplicate metadata key", "# tool_version=0.1.0\n", "# tool_version=0.1.0\n# name=x\n",
       "cal.csv:6: name: duplicate metadata key (first on line 2)"},
      {"wrong header", "parameter,value,unit\n", "parameter,value\n",
       "cal.csv:7: unit: header column 3 must be 'unit', found 'end of line'"},
      {"typo in a parameter name", c2 + ",0.61,", "asmc.fsmpc.c3,0.61,",
       at(c2, 1) + "asmc.fsmpc.c3: unknown parameter"},
      {"missing parameter", c2 + ",0.61,1/(mm^2 s)\n", "", "cal.csv: asmc.fsmpc.c2: required parameter missing"},
      {"duplicate parameter", c2 + ",0.61,1/(mm^2 s)\n", c2 + ",0.61,1/(mm^2 s)\n" + c2 + ",0.62,1/(mm^2 s)\n",
       "cal.csv:" + std::to_string(line_of(c2) + 1) + ":1: asmc.fsmpc.c2: duplicate parameter (first on line " +
           std::to_string(line_of(c2)) + ")"},
      {"decimal comma", c2 + ",0.61,", c2 + ",0,61,",
       at(c2) + c2 + ": row has 4 fields, needs 3 (parameter, value, unit)"},
      {"hexadecimal", c2 + ",0.61,", c2 + ",0x10,", at(c2, 15) + c2 + ": trailing characters 'x10' after 0"},
      {"unit glued to the number", "trajectory.t1_ms,100,", "trajectory.t1_ms,100ms,",
       at("trajectory.t1_ms", 18) + "trajectory.t1_ms: trailing characters 'ms' after 100"},
      {"nan", c2 + ",0.61,", c2 + ",nan,", at(c2, 15) + c2 + ": 'nan' is not a finite number"},
      {"inf", c2 + ",0.61,", c2 + ",-inf,", at(c2, 15) + c2 + ": '-inf' is not a finite number"},
      {"empty value", c2 + ",0.61,", c2 + ",,", at(c2, 15) + c2 + ": empty field, a number is required"},
      {"out of range", c2 + ",0.61,", c2 + ",500,", at(c2, 15) + c2 + ": 500 is out of range (allowed 0 .. 200)"},
      {"below range", "asmc.fsmpc.law.rho,0.5,", "asmc.fsmpc.law.rho,0.01,",
       at("asmc.fsmpc.law.rho", 20) + "asmc.fsmpc.law.rho: 0.01 is out of range (allowed 0.05 .. 0.5)"},
      {"wrong unit", c2 + ",0.61,1/(mm^2 s)", c2 + ",0.61,mm",
       at(c2, 20) + c2 + ": unit must be '1/(mm^2 s)', found 'mm'"},
      {"bad boolean", "asmc.fsmpc.law.bounded,true,", "asmc.fsmpc.law.bounded,1,",
       at("asmc.fsmpc.law.bounded", 24) + "asmc.fsmpc.law.bounded: '1' is not true or false"},
      {"bad rule label", "NB,PB,PB,PM,PM,PS,PZ,NZ\n", "NB,PB,PB,ZO,PM,PS,PZ,NZ\n",
       "cal.csv:" + std::to_string(rules_dw_line + 1) +
           ":10: asmc.fuzzy.rules.dw_code: 'ZO' is not an output set (NB NM NS NZ PZ PS PM PB)"},
      {"rule row missing", "PB,NZ,PZ,PS,PM,PM,PB,PB\n", "",
       "cal.csv:" + std::to_string(rules_dw_line + 7) +
           ": asmc.fuzzy.rules.dw_code: rule table row PB missing (7 rows s = NB NM NS ZO PS PM PB)"},
      {"rule row out of order", "NM,PB,PM,PS,PS,PZ,NZ,NZ\n", "NS,PB,PM,PS,PS,PZ,NZ,NZ\n",
       "cal.csv:" + std::to_string(rules_dw_line + 2) +
           ":1: asmc.fuzzy.rules.dw_code: row 2 must start with 'NM', found 'NS'"},
      {"rule table missing", "asmc.fuzzy.rules.dlambda_code,", "asmc.fuzzy.rules.dlambda_cod,",
       "cal.csv:" + std::to_string(rules_dw_line + 9) + ":1: asmc.fuzzy.rules.dlambda_cod: unknown parameter"},
      {"output centres not increasing", "asmc.fuzzy.output_centre[3],-0.25,", "asmc.fuzzy.output_centre[3],-2.5,",
       at("asmc.fuzzy.output_centre[3]") + "asmc.fuzzy.output_centre[3]: output centres must increase strictly"},
      {"clutch min current above max", "clutch.min_current_A,0,A\nclutch.max_current_A,2.5,A",
       "clutch.min_current_A,1,A\nclutch.max_current_A,0.5,A",
       at("clutch.min_current_A") + "clutch.min_current_A: must not exceed clutch.max_current_A"},
      {"super-twisting output range empty", "asmc.smpc.law.output_min,-1,", "asmc.smpc.law.output_min,0,",
       at("asmc.smpc.law.output_min") + "asmc.smpc.law.output_min: must be below asmc.smpc.law.output_max"},
  };
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_CALIB_CALIBRATION_FILE_EDITS_HPP
