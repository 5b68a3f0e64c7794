#include "amtcal/calib/problems/shift_problem.hpp"

#include <cmath>
#include <stdexcept>

#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/opt/moo_run.hpp"

namespace amtcal::calib::opt {
namespace {

class ShiftEvaluator : public Evaluator {
 public:
  ShiftEvaluator(const plant::PlantParams& params, const SyncBenchSetup& setup, const SyncShiftRun& run,
                 const PreShiftState& pre_shift)
      : bench_(params, setup, pre_shift), run_(run) {}

  Evaluation evaluate(const Vector& x) override {
    if (x.size() != 3) throw std::invalid_argument("the shift problem has 3 decision variables (t1, t2, t3)");
    SyncShiftRun run = run_;
    run.t1_ms = x[0];
    run.t2_ms = x[1];
    run.t3_ms = x[2];
    run.stop_once_evaluated = true;  // only D and tsyn are needed
    const SyncShiftResult r = bench_.run(run);
    Evaluation e;
    const std::string why = r.failure(bench_.setup().to_gear);
    if (!why.empty()) {
      e.ok = false;
      e.failure = why;
      return e;  // the batch evaluator scores it with worst_objectives()
    }
    e.objectives = {r.criteria.D_m_s3, r.criteria.tsyn_ms};
    return e;
  }

 private:
  SyncShiftBench bench_;
  SyncShiftRun run_;
};

}  // namespace

ShiftProblem::ShiftProblem(const plant::PlantParams& params, const SyncBenchSetup& setup, const SyncShiftRun& run)
    : params_(params), setup_(setup), run_(run), pre_shift_(SyncShiftBench(params, setup).pre_shift()) {}

Bounds ShiftProblem::box() { return Bounds{Vector(3, kMinDuration_ms), Vector(3, kMaxDuration_ms)}; }

std::string ShiftProblem::decision_error(const Vector& x, double decision_step_ms) {
  if (x.size() != 3) return "has " + std::to_string(x.size()) + " values, (t1, t2, t3) expected";
  for (double v : x) {
    if (!std::isfinite(v) || v < kMinDuration_ms || v > kMaxDuration_ms) {
      return format_double_exact(v) + " ms is outside the decision box [" + format_double_exact(kMinDuration_ms) +
             ", " + format_double_exact(kMaxDuration_ms) + "] ms";
    }
  }
  if (snap_to_decision_grid(x, box(), Vector(3, decision_step_ms)) != x) {
    return "not on the " + format_double_exact(decision_step_ms) + " ms decision grid";
  }
  return "";
}

std::unique_ptr<Evaluator> ShiftProblem::make_evaluator() const {
  return std::make_unique<ShiftEvaluator>(params_, setup_, run_, pre_shift_);
}

}  // namespace amtcal::calib::opt
