// SiL benchmark: one complete 1->2 synchronizer-shift evaluation from the saved pre-shift state
// to the evaluated criteria (restore plant and TCU state, co-simulation at 1 ms, shift-quality
// evaluation), on one core. The evaluation stops once the criteria are known (2 ms after t_end,
// 331 simulated ms for the middle pick; SyncShiftRun::stop_once_evaluated, what the optimizers
// and campaigns run); "full" simulates the whole trajectory and the 60 ms tail (418 ms), as the
// amtcal-sil CLI does for its trace and the GA tuning for its fixed-window objective. Counters: ms per evaluation (the
// headline figure, goal <= 10 ms; the benchmark's CPU time per iteration), and the split between TCU code (sensors,
// conditioning, actuator control) and Plant::advance, measured inside the loop with the thread's
// CPU clock.
#include <benchmark/benchmark.h>

#include "amtcal/calib/sil/sync_shift.hpp"

namespace {

using namespace amtcal::calib;

void BM_SilShiftEvaluation(benchmark::State& state) {
  amtcal::plant::PlantParams params = amtcal::plant::lupo_amt_parameters();
  params.solver.method = static_cast<amtcal::plant::IntegrationMethod>(state.range(1));
  SyncShiftBench bench(params, SyncBenchSetup{});
  SyncShiftRun run;  // thesis middle pick (92, 182, 84) ms, ASMC, no noise
  run.stop_once_evaluated = state.range(2) == 0;
  const bool split = state.range(0) != 0;
  double tcu_s = 0.0, plant_s = 0.0;
  long evaluations = 0, failures = 0;
  for (auto _ : state) {
    const SyncShiftResult r = bench.run(run, split);
    benchmark::DoNotOptimize(r.criteria.D_m_s3);
    tcu_s += r.tcu_cpu_s;
    plant_s += r.plant_cpu_s;
    ++evaluations;
    if (!r.completed(2)) ++failures;
  }
  if (split) {
    state.counters["tcu_ms_per_eval"] = 1e3 * tcu_s / static_cast<double>(evaluations);
    state.counters["plant_ms_per_eval"] = 1e3 * plant_s / static_cast<double>(evaluations);
  }
  state.counters["failures"] = static_cast<double>(failures);
}
// First argument 0: no timing inside the loop (the plain figure); 1: with the TCU/plant split.
// Second: the plant's integrator (0 = CVODE BDF, the default; 1 = ARKODE ESDIRK). Third: 0 = stop
// once evaluated (the default evaluation), 1 = full trajectory and tail.
constexpr long kBdf = static_cast<long>(amtcal::plant::IntegrationMethod::CvodeBdf);
constexpr long kEsdirk = static_cast<long>(amtcal::plant::IntegrationMethod::ArkodeDirk);
BENCHMARK(BM_SilShiftEvaluation)
    ->ArgNames({"split", "method", "full"})
    ->Args({0, kBdf, 0})
    ->Args({1, kBdf, 0})
    ->Args({0, kBdf, 1})
    ->Args({0, kEsdirk, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
