// The shift problem of thesis §5 (eq. 5.1) for the multi-objective optimizers: decision
// p = (t1, t2, t3) in [75, 250] ms, objectives (D in m/s^3, tsyn in ms), both minimized,
// evaluated by the SiL synchronizer shift. The pre-shift state is computed once; each
// Evaluator owns its own plant and TCU state, restored from a copy of that snapshot, so
// evaluations on different threads share nothing mutable and give identical results.
#ifndef AMTCAL_CALIB_OPT_SHIFT_PROBLEM_HPP
#define AMTCAL_CALIB_OPT_SHIFT_PROBLEM_HPP

#include <string>

#include "amtcal/calib/opt/problem.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"

namespace amtcal::calib::opt {

class ShiftProblem : public Problem {
 public:
  static constexpr double kMinDuration_ms = 75.0;
  static constexpr double kMaxDuration_ms = 250.0;

  /// `run` supplies controller, noise, seed and tail; its durations are replaced by x.
  ShiftProblem(const plant::PlantParams& params, const SyncBenchSetup& setup, const SyncShiftRun& run);

  /// The decision box [75, 250]^3 ms.
  static Bounds box();
  /// Why x cannot be a point a run evaluated with this decision grid (0 = continuous): not
  /// three finite values in the box on the grid; empty if it can.
  static std::string decision_error(const Vector& x, double decision_step_ms);

  std::string name() const override { return "sil-shift"; }
  Bounds bounds() const override { return box(); }
  std::size_t objective_count() const override { return 2; }
  std::unique_ptr<Evaluator> make_evaluator() const override;

  const PreShiftState& pre_shift() const { return pre_shift_; }

 private:
  plant::PlantParams params_;
  SyncBenchSetup setup_;
  SyncShiftRun run_;
  PreShiftState pre_shift_;
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SHIFT_PROBLEM_HPP
