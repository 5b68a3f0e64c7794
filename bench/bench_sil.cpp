// SiL benchmark: one complete 1->2 synchronizer-shift evaluation from the saved pre-shift state
// to the evaluated criteria (restore plant and TCU state, 358 + 60 simulated ms of co-simulation
// at 1 ms, shift-quality evaluation), on one core. Counters: ms per evaluation (the issue's
// figure, goal <= 10 ms), and the split between TCU code (sensors, conditioning, actuator
// control) and Plant::advance, measured inside the loop with steady_clock.
#include <benchmark/benchmark.h>

#include "amtcal/calib/sync_shift.hpp"

namespace {

using namespace amtcal::calib;

void BM_SilShiftEvaluation(benchmark::State& state) {
  amtcal::plant::PlantParams params = amtcal::plant::lupo_amt_parameters();
  params.solver.method = static_cast<amtcal::plant::IntegrationMethod>(state.range(1));
  SyncShiftBench bench(params, SyncBenchSetup{});
  const SyncShiftRun run;  // thesis middle pick (92, 182, 84) ms, ASMC, no noise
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
  state.counters["ms_per_evaluation"] = benchmark::Counter(static_cast<double>(evaluations) * 1e-3,
                                                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  if (split) {
    state.counters["tcu_ms_per_eval"] = 1e3 * tcu_s / static_cast<double>(evaluations);
    state.counters["plant_ms_per_eval"] = 1e3 * plant_s / static_cast<double>(evaluations);
  }
  state.counters["failures"] = static_cast<double>(failures);
}
// First argument 0: no timing inside the loop (the plain figure); 1: with the TCU/plant split.
// Second argument: the plant's integrator (0 = CVODE BDF, 1 = ARKODE ESDIRK, the default).
BENCHMARK(BM_SilShiftEvaluation)
    ->ArgNames({"split", "method"})
    ->Args({0, static_cast<long>(amtcal::plant::IntegrationMethod::ArkodeDirk)})
    ->Args({1, static_cast<long>(amtcal::plant::IntegrationMethod::ArkodeDirk)})
    ->Args({0, static_cast<long>(amtcal::plant::IntegrationMethod::CvodeBdf)})
    ->Unit(benchmark::kMillisecond);

}  // namespace
