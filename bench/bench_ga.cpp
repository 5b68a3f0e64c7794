// The GA's own cost (thesis §3.3.1: selection, crossover, mutation, decoding, truncation and
// the batch hand-off) per generation, on an objective that costs next to nothing, with the
// chromosomes of Table 3.2: 49 bits / population 60 (SMC stages) and 294 bits / population 200
// (fuzzy rule base). Compare with one SiL evaluation (a shift, hundreds of 1 ms steps).
#include <benchmark/benchmark.h>

#include "amtcal/calib/opt/ga.hpp"

namespace {

using namespace amtcal::calib::opt;

amtcal::calib::opt::Vector cheap_sum_of_squares(const Vector& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return {s};
}

/// 3 x 12 + 13 = 49 bits, as the SMC stages of Table 3.2 (c1, c2, lambda, W at precision 0.1).
GeneLayout smc_layout() {
  return GeneLayout({Gene::real("c1", 0.0, 409.5, 0.1), Gene::real("c2", 0.0, 409.5, 0.1),
                     Gene::real("lambda", 0.0, 409.5, 0.1), Gene::real("W", 0.0, 819.1, 0.1)});
}

/// 2 outputs x 49 rules x 3 bits = 294 bits (Table 3.2, fuzzy stage).
GeneLayout fuzzy_layout() {
  GeneLayout layout;
  for (int k = 0; k < 2 * 49; ++k) layout.add(Gene::set_index("rule", 8));
  return layout;
}

void run_generations(benchmark::State& st, const GeneLayout& layout, std::size_t population) {
  const FunctionProblem problem("cheap", layout.bounds(), 1, cheap_sum_of_squares);
  BatchEvaluator evaluator(problem, static_cast<unsigned>(st.range(0)));
  GaSettings settings;
  settings.population_size = population;
  settings.max_generations = 30;
  for (auto _ : st) {
    GaResult r = run_ga(evaluator, layout, settings);
    benchmark::DoNotOptimize(r.best.objective);
  }
  // One iteration is the initial population plus 30 generations; report the wall time per
  // generation (UseRealTime: with 2 threads the work is not in the main thread's CPU time).
  st.counters["time_per_generation"] =
      benchmark::Counter(31.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_GaSmcStage49Bits(benchmark::State& st) { run_generations(st, smc_layout(), 60); }
void BM_GaFuzzyStage294Bits(benchmark::State& st) { run_generations(st, fuzzy_layout(), 200); }

}  // namespace

// Argument: evaluator threads.
BENCHMARK(BM_GaSmcStage49Bits)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaFuzzyStage294Bits)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
