// Controller tuning on the SiL synchronizer shift (thesis §3.3.2): one minimized objective, the
// position-tracking e_NRMS of eq. 3.20 as a FRACTION (the GA's fitness eq. 3.21 expects it so),
// averaged over the stage's trajectory cases, with a selectable subset of the actuator
// calibration as the decision vector:
//   * parameter genes: any floats of tcu::kActuatorParamRanges, coded on [min, max] at the
//     precision eps (eq. 3.18/3.19), the table's range unless the stage overrides it;
//   * or the fuzzy rule base: 2 x 49 set indices 0..7 (NB..PB), 294 bits (Table 3.2).
// Everything not in the decision vector comes from the base calibration (the previous stage's
// result). The pre-shift state is computed once; each Evaluator owns its own SyncShiftBench
// (plant + TCU state restored from a copy of the snapshot), so threads share nothing mutable.
//
// Scoring (docs/TUNING.md): the e_NRMS of the true sleeve position against the TCU reference over
// the fixed window of calib/tracking_comparison (trigger to end of trajectory + tail). A shift that
// does not complete (sleeve blocked, target gear not engaged, the dogs meeting a speed difference
// above the evaluator's limit) keeps its e_NRMS plus a penalty of 1 (100 %), so the GA still sees
// which of two bad calibrations is less bad but never prefers it to a completed one; a plant
// failure is a scored failure (worst objective, cause logged).
//
// Engagement checks: the tracking cases are shifts of one gear pair, so they cannot see a
// calibration that lifts the sleeve off the ring in another gear. Every shift of the cases and of
// the engagement checks (the first case's trajectory in further gear pairs, scored on engagement
// only) must lock on the ring once and complete: each further lock adds kRelockPenalty, each
// incomplete check kIncompleteShiftPenalty, both divided by the number of cases.
//
// Optional valve-effort term (not in the thesis): effort_weight_pct_per_A_s x the mean total
// variation of the PCV current targets per second (SyncShiftResult::current_target_variation_A_s)
// is added, as e_NRMS percent. e_NRMS alone rewards the highest sliding-mode gains, and those run
// the valves in a limit cycle (0.6 <-> 1.5 A every ~8 ms) that wears them and costs the plant
// solver most of its steps; the weight says how much tracking an A/s of valve travel is worth.
#ifndef AMTCAL_CALIB_OPT_CONTROLLER_TUNING_HPP
#define AMTCAL_CALIB_OPT_CONTROLLER_TUNING_HPP

#include <string>
#include <vector>

#include "amtcal/calib/opt/binary_coding.hpp"
#include "amtcal/calib/opt/problem.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/tcu/actuator_calibration_ranges.hpp"

namespace amtcal::calib::opt {

/// One tuned float: which one and its GA coding.
struct TunedParameter {
  tcu::ActuatorParamId id = tcu::ActuatorParamId::FsmpcC1;
  double min = 0.0, max = 0.0, precision = 0.1;
  /// The table's range and precision for the parameter named `name` (e.g. "asmc.fsmpc.c1_per_s");
  /// throws std::invalid_argument for an unknown name.
  static TunedParameter from_table(const std::string& name);
  std::string name() const;
};

/// A trajectory the stage is scored on.
struct TuningCase {
  double t1_ms = 92.0, t2_ms = 182.0, t3_ms = 84.0;
};

struct ControllerTuningSpec {
  std::vector<TunedParameter> parameters;  ///< empty when tuning the rule base
  bool fuzzy_rules = false;                ///< the 294-bit rule base instead of parameters
  tcu::ActuatorCalibration base{};         ///< everything not tuned; flags (SMPC/fuzzy on/off) too
  std::vector<TuningCase> cases{TuningCase{}};
  bool noise = false;
  std::uint64_t noise_seed = 1;
  int tail_ms = 60;
  /// e_NRMS percent added per A/s of current-target variation (0: e_NRMS alone, as the thesis).
  double effort_weight_pct_per_A_s = 0.0;
  /// Further gear pairs the first case's trajectory is run in, for the lock-once and completion
  /// checks (their tracking is not scored).
  std::vector<SyncBenchSetup> engagement_checks;
};

/// Penalty added to the e_NRMS fraction of a shift that did not complete.
constexpr double kIncompleteShiftPenalty = 1.0;
/// Penalty per lock on the ring beyond the first (a lift-off and re-impact), as an e_NRMS fraction:
/// 10 %, more than the whole tracking error of any usable calibration (about 1 %), so a
/// calibration that re-locks never wins against one that does not.
constexpr double kRelockPenalty = 0.1;

/// e_NRMS of every case with calibration `cal` on `bench`, as a fraction (mean), and whether all
/// completed; shared by the evaluator and the job's before/after report.
struct TrackingScore {
  double e_nrms = 0.0;      ///< mean fixed-window e_NRMS over the cases, fraction
  double effort_A_s = 0.0;  ///< mean current-target variation over the cases, A/s
  /// e_nrms + effort_weight_pct_per_A_s / 100 x effort_A_s + kIncompleteShiftPenalty per
  /// incomplete case / cases
  double objective = 0.0;
  bool all_completed = true;  ///< every case and every engagement check completed
  int extra_locks = 0;        ///< locks on the ring beyond one per shift, over cases and checks
  std::string failure;        ///< first plant failure (then no score), incomplete shift or re-lock
  bool plant_failed = false;
};

/// The benches a score needs: the tracking cases' and one per engagement check.
struct TuningBenches {
  SyncShiftBench cases;
  std::vector<SyncShiftBench> checks;
};
TrackingScore score_tracking(TuningBenches& benches, const tcu::ActuatorCalibration& cal,
                             const ControllerTuningSpec& spec);

class ControllerTuningProblem : public Problem {
 public:
  /// Throws std::invalid_argument for an empty decision vector, an unknown or repeated parameter,
  /// a range outside the table's, no cases, or durations outside [1, 2000] ms.
  ControllerTuningProblem(const plant::PlantParams& params, const SyncBenchSetup& setup, ControllerTuningSpec spec);

  std::string name() const override { return spec_.fuzzy_rules ? "sil-tuning-fuzzy-rules" : "sil-tuning"; }
  Bounds bounds() const override { return layout_.bounds(); }
  std::size_t objective_count() const override { return 1; }
  std::unique_ptr<Evaluator> make_evaluator() const override;

  /// The GA coding of the decision vector (Gene::real per parameter, Gene::set_index(8) per rule).
  const GeneLayout& layout() const { return layout_; }
  /// The base with x applied.
  tcu::ActuatorCalibration calibration_for(const Vector& x) const;
  /// The base's values of the decision vector (to seed the initial population).
  Vector decision_of(const tcu::ActuatorCalibration& cal) const;
  const ControllerTuningSpec& spec() const { return spec_; }
  const PreShiftState& pre_shift() const { return pre_shift_; }
  /// Benches at the pre-shift states (computed once in the constructor), one set per evaluator.
  TuningBenches make_benches() const;
  const plant::PlantParams& plant_params() const { return params_; }
  const SyncBenchSetup& setup() const { return setup_; }

 private:
  plant::PlantParams params_;
  SyncBenchSetup setup_;
  ControllerTuningSpec spec_;
  GeneLayout layout_;
  PreShiftState pre_shift_;
  std::vector<PreShiftState> check_pre_shifts_;  ///< one per spec_.engagement_checks
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_CONTROLLER_TUNING_HPP
