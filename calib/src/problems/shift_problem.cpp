#include "amtcal/calib/problems/shift_problem.hpp"

#include <stdexcept>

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

Bounds ShiftProblem::bounds() const { return Bounds{Vector(3, kMinDuration_ms), Vector(3, kMaxDuration_ms)}; }

std::unique_ptr<Evaluator> ShiftProblem::make_evaluator() const {
  return std::make_unique<ShiftEvaluator>(params_, setup_, run_, pre_shift_);
}

}  // namespace amtcal::calib::opt
