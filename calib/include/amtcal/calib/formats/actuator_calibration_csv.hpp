// The actuator calibration file (docs/TUNING.md, "Calibration file"): every field of
// tcu::ActuatorCalibration in one CSV, parameters with their units, the two fuzzy rule tables
// (dW, dlambda) as readable 7x7 blocks. `amtcal-calib tune` writes it, `amtcal-sil
// --calibration FILE` and the optimization jobs load it, and the TCU build compiles it in as
// constant data (cmake/generators/amtcal_calgen.py, the same format implemented twice; the ctest
// CalibrationFile.GeneratorAgreesWithTheReaderOnEveryBadFile feeds both the same bad files). The
// field list of both comes from the calibration schema, tcu/calibration/schema.toml.
//
//   # amtcal-calibration 1
//   # name=actuator_default
//   # source=amtcal-calib tune --config configs/tune_thesis.toml (seed 1)
//   # created=2026-12-12T14:00:00Z
//   # tool_version=0.1.0
//   parameter,value,unit
//   trajectory.neutral_mm,20,mm
//   ...                                  (every scalar exactly once, any order)
//   asmc.fuzzy_enabled,true,bool
//   asmc.fuzzy.rules.dw_code,NB,NM,NS,ZO,PS,PM,PB     (columns: s_dot sets)
//   NB,PB,PB,PM,PM,PS,PZ,NZ                             (row: s set; cells: output sets)
//   ... 7 rows, then the same block for asmc.fuzzy.rules.dlambda_code
//
// Values are checked against tcu::kActuatorFields (generated from the schema: every row with its
// unit and range) and tcu::kActuatorConstraints; the unit column must match. Floats are written in the
// shortest text that reads back to the same float, so format -> parse -> format is exact.
#ifndef AMTCAL_CALIB_ACTUATOR_CALIBRATION_CSV_HPP
#define AMTCAL_CALIB_ACTUATOR_CALIBRATION_CSV_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/tcu/actuator_calibration.hpp"

namespace amtcal::calib {

/// Provenance lines of the file (all required when reading).
struct CalibrationMetadata {
  std::string name = "actuator_calibration";
  std::string source;   ///< the command / job that produced it
  std::string created;  ///< ISO 8601
  std::string tool_version;
};

struct ActuatorCalibrationFile {
  CalibrationMetadata metadata;
  tcu::ActuatorCalibration calibration{};
};

/// One scalar row of the file: name (the C++ member path), unit, allowed range, boolean or not.
struct CalibrationField {
  std::string name;
  std::string unit;  ///< "bool" for the flags
  float min = 0.0F;
  float max = 0.0F;
  bool is_bool = false;
};

/// Every scalar field in file order (tcu::kActuatorFields): the 87 GA-tunable floats of
/// tcu::kActuatorParamRanges, then the super-twisting form fields of the four SMCs and the flags.
const std::vector<CalibrationField>& actuator_calibration_fields();

/// Throws InputError (file:line:column: field: reason) for anything the format forbids:
/// missing schema line, unknown / duplicate / missing keys or parameters, a wrong unit, a
/// value that is not one finite number in range (`1,5`, `0x10`, `12ms`, `nan`), a bad rule
/// label, a block of the wrong shape, output centres not increasing, clutch min current
/// above max, super-twisting output_min not below output_max.
ActuatorCalibrationFile parse_actuator_calibration_csv(const std::string& text, const std::string& name);
ActuatorCalibrationFile read_actuator_calibration_csv(const std::filesystem::path& path);

/// The file text (write it with write_file_atomically). parse(format(x)) == x field for field.
std::string format_actuator_calibration_csv(const ActuatorCalibrationFile& file);

/// Field-by-field equality (floats compared exactly, rule codes, flags).
bool same_calibration(const tcu::ActuatorCalibration& a, const tcu::ActuatorCalibration& b);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_ACTUATOR_CALIBRATION_CSV_HPP
