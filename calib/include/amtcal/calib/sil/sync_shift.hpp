// SiL run kind (a), the synchronizer shift: the thesis's §3.4 / §6.2.1 (Fig. 6.4) configuration.
// Neutral, clutch held open by the TCU's clutch controller, the input shaft spinning at the
// speed of the gear the shift comes from; the real TCU actuator control (trajectory (t1, t2, t3),
// ASMC or PI, current loops with dither) drives the sleeve from neutral into the target gear.
//
// Co-simulation (docs/SCENARIOS.md): the TCU is stepped at exactly 1 ms; per step the sensor
// model reads the plant state, the TCU's input conditioning and actuator control compute the
// duties, and the plant advances 1 ms with those inputs held (zero-order hold). Deterministic:
// the same setup, run and seed give a bit-identical trace.
//
// The pre-shift state (plant snapshot + TCU state after settling in neutral) is computed once;
// every run restores it, so many evaluations start from exactly the same state.
#ifndef AMTCAL_CALIB_SYNC_SHIFT_HPP
#define AMTCAL_CALIB_SYNC_SHIFT_HPP

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/calib/sil/co_simulation.hpp"
#include "amtcal/calib/sil/sil_trace_recorder.hpp"
#include "amtcal/plant/plant.hpp"
#include "amtcal/tcu/actuator_calibration.hpp"
#include "amtcal/tcu/actuator_control.hpp"
#include "amtcal/tcu/input_conditioning.hpp"
#include "amtcal/tcu/trajectory_map.hpp"

namespace amtcal::calib {

/// The synchronizer position controllers of Tables 3.6 / 3.7.
enum class SyncController : std::uint8_t { Asmc, AsmcNoFuzzy, AsmcNoSmpc, Pi };

/// "asmc", "asmc-nofuzzy", "asmc-nosmpc", "pi".
const char* controller_name(SyncController c);
std::optional<SyncController> controller_from_name(std::string_view name);
const std::vector<SyncController>& all_controllers();

/// A calibration (default: the TCU's compiled one; or e.g. one read from a calibration file) with
/// the controller variant switched on: the ablations of Table 3.6 or the PI baseline. The
/// trajectory durations are not part of it: they reach the TCU through the actuator command.
tcu::ActuatorCalibration actuator_calibration_for(
    SyncController c, const tcu::ActuatorCalibration& base = tcu::default_actuator_calibration());

/// Where a synchronizer shift starts.
struct SyncBenchSetup {
  int from_gear = 1;                      ///< the input shaft turns at input_shaft_speed_rpm as if in this gear
  int to_gear = 2;                        ///< gear engaged by the shift (1..5)
  double input_shaft_speed_rpm = 1660.0;  ///< n1 at the trigger (thesis §6.2.1: 1660 1/min in 1st)
  /// Bench speed mode (§6.2.1 load motor): wheels held at the from-gear speed. Then the body does
  /// not move and the seat acceleration, hence D, apos, jpos, jneg, is zero; the default lets the
  /// vehicle roll (the torque-free phase of a real shift), so the comfort criteria mean something.
  bool output_speed_held = false;
  double accumulator_pressure_bar = 45.0;
  double battery_voltage_V = 13.5;
  int settle_ms = 40;  ///< neutral hold (gate selection) before the snapshot
  /// Road grade under the rolling vehicle (positive uphill): the body decelerates by about
  /// g sin(grade) during the torque-free shift, which the seat acceleration and so D see.
  double road_grade_rad = 0.0;
};

/// The map lookup of a vehicle TCU for a bench shift (SyncShiftRun::from_maps).
struct TrajectoryFromMaps {
  const tcu::TrajectoryMapSet* maps = &tcu::compiled_trajectory_maps();
  tcu::ShiftKind kind = tcu::ShiftKind::PowerUpshift;
  tcu::DrivingMode mode = tcu::DrivingMode::Middle;
  float input_torque_Nm = 0.0F;
};

/// One shift from the pre-shift state.
struct SyncShiftRun {
  double t1_ms = 92.0, t2_ms = 182.0, t3_ms = 84.0;  ///< thesis middle pick (Table 6.3)
  SyncController controller = SyncController::Asmc;
  bool noise = false;      ///< sensor noise (Fig. 3.28 position noise and the other channels)
  std::uint64_t seed = 1;  ///< sensor-noise seed
  int tail_ms = 60;        ///< simulated after the trajectory's end (unless stop_once_evaluated ends the run earlier)
  /// End the run as soon as the criteria are known: kEvaluatedMargin_ms after the evaluator's
  /// t_end (the sleeve in the end window) with the target gear engaged, instead of simulating the
  /// rest of the trajectory and the tail. The criteria are then the same bit for bit: every one of
  /// them reads the trace only up to the sample after t_end (calib/shift_quality.hpp), and the
  /// run up to there is the same. Set by what needs only the criteria (the optimizers' shift
  /// problems, the campaign's pick re-runs, the benchmark). Off by default: the trace,
  /// stage_sequence and the fixed-window tracking figures (tracking_comparison.hpp, the GA's
  /// objective) cover the whole trajectory and tail only without it.
  bool stop_once_evaluated = false;
  /// A full actuator calibration (e.g. a tuned one, calib/actuator_calibration_csv): used as it
  /// is; `controller` is then ignored. Empty: actuator_calibration_for(controller).
  std::optional<tcu::ActuatorCalibration> calibration;
  /// Take (t1, t2, t3) from these maps the way tcu_step does (shift_trajectory_durations: the
  /// cell of this shift, or the calibration's default durations where no map covers it) instead
  /// of t1_ms..t3_ms; the shift speed is n1 at the trigger.
  std::optional<TrajectoryFromMaps> from_maps;
  /// Sees every plant input of the run, as the plant is advanced with it (the solver profiler
  /// replays them); empty: none.
  std::function<void(const plant::PlantInputs&)> plant_input_observer;
};

/// The actuator calibration a run uses (its own, or the compiled default with its controller).
tcu::ActuatorCalibration run_calibration(const SyncShiftRun& run);

/// Samples recorded after t_end when a run stops once evaluated: the evaluator reads the first
/// sample at or after t_end (interpolated crossing) and the one after it (central-difference
/// jerk); the output-speed acceleration source one more (the speed's central difference).
inline constexpr int kEvaluatedMargin_ms = 2;

struct SyncShiftResult {
  std::optional<SilError> error;
  ShiftCriteria criteria;           ///< evaluated on the recorded trace
  std::vector<int> stage_sequence;  ///< synchronizer stages (plant truth) in the order seen, repeats merged
  int final_engaged_gear = 0;
  int steps = 0;             ///< TCU steps run
  double tcu_cpu_s = 0.0;    ///< thread CPU time in the TCU code (sensors, conditioning, control), if measured
  double plant_cpu_s = 0.0;  ///< thread CPU time in Plant::advance, if measured
  /// Valve effort: sum of |change of the current target| of PCV1 and PCV2 over every TCU step
  /// of the run, A. The sliding-mode limit cycle shows here (0.6 <-> 1.5 A every few ms).
  double current_target_variation_A = 0.0;
  /// Locks of the sleeve on the ring in this shift (ring_locks.hpp): 1 for a clean shift.
  int ring_locks() const;
  /// current_target_variation_A per second of the run (steps ms), A/s; 0 for an empty run.
  double current_target_variation_A_s() const;
  /// No plant failure, the evaluator found every phase and the target gear is engaged.
  bool completed(int to_gear) const;
  /// Why not completed (empty when it was).
  std::string failure(int to_gear) const;
};

/// Everything a run restores.
struct PreShiftState {
  plant::PlantSnapshot plant;
  tcu::ActuatorControlState actuator;
  tcu::InputConditioningState conditioning;
};

/// Phase positions and K of a shift from_gear -> to_gear for the evaluator (sensor frame, the
/// TCU's default trajectory geometry and engaged window); from_gear 0 (from neutral, a launch)
/// leaves K to the evaluator (the sign of delta omega).
EvaluationSettings shift_evaluation_settings(int from_gear, int to_gear);
/// The same with the plant's output_speed_to_road_m_rad (r_wheel / i_final), so the output-speed
/// acceleration source can evaluate the shift (the source itself stays the default, seat), and
/// the plant's dog contact position, so the residual speed difference at dog contact is evaluated.
EvaluationSettings shift_evaluation_settings(const plant::PlantParams& params, int from_gear, int to_gear);

class SyncShiftBench {
 public:
  /// Builds the plant at the setup's operating point and settles it in neutral with the TCU
  /// holding the sleeve. Throws std::invalid_argument for a setup the plant cannot represent
  /// and std::runtime_error if the plant fails while settling.
  SyncShiftBench(const plant::PlantParams& params, const SyncBenchSetup& setup);
  /// A bench that starts from a given pre-shift state (each optimizer worker gets a copy).
  SyncShiftBench(const plant::PlantParams& params, const SyncBenchSetup& setup, const PreShiftState& pre_shift);

  const PreShiftState& pre_shift() const { return pre_; }
  const SyncBenchSetup& setup() const { return setup_; }
  /// Phase positions, K and the output-speed factor of this shift for the evaluator (sensor frame).
  EvaluationSettings evaluation_settings() const;

  /// Runs one shift from the pre-shift state, recording into recorder (cleared first).
  SyncShiftResult run(const SyncShiftRun& run, TraceRecorder& recorder, bool measure_time = false);
  /// The same with an internal recorder (evaluator columns only).
  SyncShiftResult run(const SyncShiftRun& run, bool measure_time = false);

 private:
  /// The (t1, t2, t3) the run commands: from the maps or t1_ms..t3_ms (checked against the TCU's
  /// duration range; std::invalid_argument outside it).
  tcu::TrajectoryDurations shift_durations(const SyncShiftRun& run, const tcu::ActuatorCalibration& cal) const;

  plant::PlantParams params_;
  SyncBenchSetup setup_;
  std::unique_ptr<plant::Plant> plant_;
  PreShiftState pre_;
  TraceRecorder own_recorder_;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SYNC_SHIFT_HPP
