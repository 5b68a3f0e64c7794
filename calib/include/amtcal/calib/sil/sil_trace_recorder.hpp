// The SiL trace recorder: one row per 1 ms TCU step with the columns the shift-quality
// evaluator reads (docs/TRACE_FORMAT.md) and a selectable set of extra signals (plant truth,
// synchronizer stage, valve currents and duties, ...). Extra columns carry their unit in the
// name; `amtcal-calib evaluate` ignores them, so a SiL trace is a valid trace file.
#ifndef AMTCAL_CALIB_SIL_TRACE_RECORDER_HPP
#define AMTCAL_CALIB_SIL_TRACE_RECORDER_HPP

#include <string>
#include <vector>

#include "amtcal/calib/formats/trace_csv.hpp"
#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/calib/quality/shift_trace.hpp"
#include "amtcal/plant/plant_io.hpp"
#include "amtcal/tcu/actuator_control.hpp"

namespace amtcal::calib {

/// Everything known at one sample: the plant state at time_s, what the sensors reported, and
/// what the TCU commanded in the step taken at time_s.
struct SilSample {
  double time_s = 0.0;  ///< since the shift trigger
  const plant::PlantOutputs* truth = nullptr;
  const plant::SensorReadings* sensors = nullptr;
  const tcu::ActuatorControlOutput* actuator = nullptr;
  bool sync_request = false;  ///< the TCU is synchronizing (trajectory running)
};

class TraceRecorder {
 public:
  /// The extra signals a recorder can add (name = CSV column, unit in the name).
  static const std::vector<std::string>& available_signals();
  /// "a, b,c" -> {"a", "b", "c"} (blanks trimmed, empty entries dropped).
  static std::vector<std::string> parse_signal_list(const std::string& comma_separated);
  /// Throws std::invalid_argument naming an unknown signal. "all" selects every signal; the name
  /// of an evaluator column (always recorded, e.g. output_shaft_speed_rpm) is accepted and adds nothing.
  explicit TraceRecorder(const std::vector<std::string>& extra_signals = {});

  void reserve(std::size_t rows);
  void record(const SilSample& s);
  void clear();

  /// The evaluator's columns (gear_position_mm is the true sleeve position; the sensor's
  /// reading is the extra signal gear_position_sensor_mm).
  const ShiftTrace& shift_trace() const { return trace_; }
  const std::vector<std::string>& extra_names() const { return extra_names_; }
  const std::vector<double>& extra_column(std::size_t i) const { return extra_[i]; }
  /// CSV text (docs/TRACE_FORMAT.md) with the settings as metadata; numbers round-trip exactly.
  std::string csv(const EvaluationSettings& settings) const;
  /// The same trace as MDF4 bytes (docs/TRACE_FORMAT.md "MDF4 measurements").
  std::string mdf4(const EvaluationSettings& settings) const;

 private:
  std::vector<ExtraColumn> extra_columns() const;
  ShiftTrace trace_;
  std::vector<std::string> extra_names_;
  std::vector<std::size_t> extra_ids_;
  std::vector<std::vector<double>> extra_;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SIL_TRACE_RECORDER_HPP
