// The binary genetic algorithm of thesis §3.3.1 (SPEC §6.1) for one minimized objective e:
//
//   initialization: n random chromosomes (or given ones first), evaluated as one batch;
//   per generation: rank-based roulette (eq. 3.22) picks parent pairs; one-point crossover
//   with probability p_c; each offspring mutated with probability p_m (bits_per_mutation
//   distinct bits inverted); round(0.5 n) offspring evaluated as one batch; truncation
//   survival of parents + offspring back to n (settings.distinct_survivors: each chromosome
//   at most once); stop at the generation limit.
//
// The GA maximizes F = 1/(1 + e) (eq. 3.21). All random numbers come from one Random seeded
// with settings.seed and are drawn in the caller's thread; evaluations go through the
// BatchEvaluator, whose results are stored by index. So for a given seed the run (history,
// best, population, evaluation count) is identical whatever the evaluator's thread count,
// as long as the problem's evaluation is a deterministic function of x. With
// settings.reuse_evaluations a decision vector already evaluated in this run is not simulated
// again (its earlier result is taken; for a deterministic evaluation the run is the same,
// with fewer evaluations). The algorithm prints nothing; progress goes to the callback.
#ifndef AMTCAL_CALIB_OPT_GA_HPP
#define AMTCAL_CALIB_OPT_GA_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/binary_coding.hpp"
#include "amtcal/calib/opt/ga_settings.hpp"

namespace amtcal::calib::opt {

/// One GA member (binary chromosome, single objective); not the multi-objective
/// opt::Individual of individual.hpp.
struct GaIndividual {
  Chromosome chromosome;
  Vector x;                ///< decoded (eq. 3.19)
  double objective = 0.0;  ///< e, minimized (worst_objectives() for a failed evaluation)
  double fitness = 0.0;    ///< F = 1/(1 + e), eq. 3.21
  bool ok = true;          ///< false: a failed evaluation, scored as the worst objective
};

/// One entry per generation, generation 0 being the initial population (Fig. 3.22's curves).
struct GenerationStats {
  std::size_t generation = 0;
  double max_fitness = 0.0;
  double mean_fitness = 0.0;
  double best_objective = 0.0;
  std::uint64_t evaluations = 0;  ///< evaluations run (not reused), cumulative
};

/// Reported after each generation (0 .. max_generations). evaluations_per_second is wall
/// clock and for display only; it is not part of the result.
struct GaProgress {
  std::size_t generation = 0;
  std::size_t max_generations = 0;
  double best_fitness = 0.0;
  double mean_fitness = 0.0;
  std::uint64_t evaluations = 0;
  double evaluations_per_second = 0.0;
};
using GaProgressCallback = std::function<void(const GaProgress&)>;

struct GaResult {
  GaIndividual best;
  std::vector<GenerationStats> history;  ///< max_generations + 1 entries
  std::vector<GaIndividual> population;  ///< the final population, fittest first
  /// Evaluations run; evaluations + reused_evaluations = n + max_generations x offspring_count.
  std::uint64_t evaluations = 0;
  std::uint64_t reused_evaluations = 0;  ///< individuals that took an earlier result (reuse_evaluations)
  std::size_t failed_evaluations = 0;    ///< scored failures (their causes: evaluator.failures())
};

/// Runs the GA on evaluator.problem(), which must have one objective (e >= 0) and a dimension
/// equal to the layout's gene count, with every gene range inside the problem's bounds.
/// `initial` (optional, at most population_size vectors) is encoded to the nearest grid points
/// and placed first in the initial population, the rest random — e.g. the current calibration,
/// so that the result (truncation keeps the best) is never worse than its grid point.
/// Throws std::invalid_argument for invalid settings (every SettingError, "field: reason", one
/// per line) or an inconsistent layout/problem; std::domain_error for a negative objective.
GaResult run_ga(BatchEvaluator& evaluator, const GeneLayout& layout, const GaSettings& settings,
                const GaProgressCallback& progress = {}, const std::vector<Vector>& initial = {});

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_GA_HPP
