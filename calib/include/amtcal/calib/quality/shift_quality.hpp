// Objective shift-quality criteria of thesis chapter 4 (SPEC §5), from a ShiftTrace.
//
// Phases (§4.5): the sleeve leaves neutral (t_begin) -> reaches the synchronization position
// (end of t1) -> the speed difference is synchronized (end of t2) -> the sleeve reaches the end
// position (t_end). Crossing instants are interpolated between samples, so durations are not
// quantized to the sample time and any duration (also outside [75, 250] ms) is measured.
#ifndef AMTCAL_CALIB_SHIFT_QUALITY_HPP
#define AMTCAL_CALIB_SHIFT_QUALITY_HPP

#include <optional>
#include <string>
#include <string_view>

#include "amtcal/calib/quality/shift_trace.hpp"

namespace amtcal::calib {

/// Where the acceleration a(t) of D, apos, jpos and jneg comes from.
/// Seat: the trace's seat_accel_m_s2 (the MiL way: the body through the seat and the seat
/// accelerometer's 20 Hz low-pass). OutputSpeed: the thesis's test bench (§6.2.2, Table 6.3),
/// a = (r_wheel / i_final) * d(omega_out)/dt from output_shaft_speed_rpm, through the same 20 Hz
/// low-pass (output_speed_acceleration.hpp).
enum class AccelerationSource { Seat, OutputSpeed };

/// "seat", "output_speed" (the JSON value and the trace metadata's spelling).
const char* acceleration_source_name(AccelerationSource s);
/// "seat", "output_speed" or "output-speed" (the command-line spelling); nullopt otherwise.
std::optional<AccelerationSource> acceleration_source_from_name(std::string_view name);

/// Default of EvaluationSettings::max_dw_at_engagement_rad_s (eq. 3.4 frame, docs/SCENARIOS.md).
inline constexpr double kMaxDwAtEngagementDefault_rad_s = 8.0;

/// Where the phases begin and end. Positions in the trace's sensor frame; the side of the
/// shift follows from sign(end - neutral).
struct EvaluationSettings {
  double neutral_position_mm = 20.0;
  double sync_position_mm = 23.1;
  double end_position_mm = 27.0;
  /// The sleeve has left neutral once it is this far from neutral towards the target.
  double leave_neutral_tolerance_mm = 0.2;
  /// The sleeve has arrived once it is this close to the end position.
  double end_tolerance_mm = 0.2;
  /// |delta omega| at or below this counts as synchronized (end of t2).
  double synchronized_speed_rad_s = 1.0;
  /// Where the sleeve's teeth meet the gear's clutch toothing (the dogs), sensor frame. Set: the
  /// residual speed difference at that instant is a criterion (dw_at_engagement_rad_s) with a
  /// hard limit; unset (a trace without it): neither.
  std::optional<double> dog_contact_position_mm;
  /// |delta omega| allowed when the dogs meet; above it the shift is not ok (docs/SCENARIOS.md,
  /// "Residual speed difference at dog contact").
  double max_dw_at_engagement_rad_s = kMaxDwAtEngagementDefault_rad_s;
  /// K of eq. 4.1-4.4: sign(omega_driving - omega_driven), -1 for upshifts, +1 for downshifts.
  /// Unset: taken from the sign of delta omega when t2 begins.
  std::optional<int> k_sign;
  /// Seat (default) or OutputSpeed, see AccelerationSource.
  AccelerationSource acceleration_source = AccelerationSource::Seat;
  /// r_wheel / i_final: metres of road per radian of the output shaft (m/rad), > 0. Needed by the
  /// OutputSpeed source; SiL sets it from the plant parameters, a CSV trace from its metadata.
  std::optional<double> output_speed_to_road_m_rad;
  /// The shift to evaluate starts at or after this time (s): earlier samples are cut off first,
  /// as if the trace began there (a vehicle run's trace also holds the launch and earlier shifts).
  std::optional<double> evaluate_from_s;
};

struct ShiftCriteria {
  bool shift_ok = false;
  std::string failure;  ///< why the shift could not be evaluated (empty when shift_ok)
  int k_sign = 0;       ///< K used (eq. 4.1): -1 upshift, +1 downshift
  AccelerationSource acceleration_source = AccelerationSource::Seat;  ///< what a(t) was
  double t_begin_s = 0.0, t2_begin_s = 0.0, t3_begin_s = 0.0, t_end_s = 0.0;
  double t1_ms = 0.0, t2_ms = 0.0, t3_ms = 0.0;
  double tsyn_ms = 0.0;          ///< eq. 4.11
  double D_m_s3 = 0.0;           ///< discomfort, eq. 4.5
  double apos_m_s2 = 0.0;        ///< acceleration peak in t2 (signed; negative for downshifts)
  double jpos_m_s3 = 0.0;        ///< steepest rise towards apos in t2 (signed like apos)
  double jneg_m_s3 = 0.0;        ///< steepest fall in t3 (signed; negative for upshifts), eq. 4.10
  std::optional<double> wear_J;  ///< eq. 4.12, needs sync_friction_torque_Nm
  /// delta omega (eq. 3.4) in the last sample before the sleeve reaches the dogs in t3, needs
  /// dog_contact_position_mm.
  std::optional<double> dw_at_engagement_rad_s;
  std::optional<double> e_nrms_pct;             ///< eq. 3.20 over t_begin..t_end, needs gear_position_ref_mm
  std::optional<double> e_max_mm, e_rms_mm;     ///< position tracking error, same window
  std::optional<double> engine_speed_drop_rpm;  ///< n_e(t_begin) - min n_e over the shift
  std::optional<double> input_speed_drop_rpm;   ///< n1(t_begin) - min n1 over the shift
};

/// Never throws for a well-formed trace: a shift whose phases cannot be found gives
/// shift_ok = false with the reason. Throws std::invalid_argument for malformed traces
/// (column length mismatch, fewer than 3 samples, non-increasing time, the chosen acceleration
/// source's column or factor missing, a trace the output-speed source cannot filter).
ShiftCriteria evaluate_shift(const ShiftTrace& trace, const EvaluationSettings& settings);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SHIFT_QUALITY_HPP
