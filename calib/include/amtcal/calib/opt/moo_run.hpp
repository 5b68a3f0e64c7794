// What every multi-objective algorithm shares: the run control (seed, generation limit,
// evaluation budget, coverage-rule termination, decision grid, progress callback), the
// result with the per-generation front history, and RunContext, through which an algorithm
// evaluates (so every evaluation, local search included, is counted and budgeted).
#ifndef AMTCAL_CALIB_OPT_MOO_RUN_HPP
#define AMTCAL_CALIB_OPT_MOO_RUN_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/individual.hpp"
#include "amtcal/calib/opt/random.hpp"

namespace amtcal::calib::opt {

struct Progress {
  std::string algorithm;
  std::size_t generation = 0;     ///< 0 = the initial population
  std::uint64_t evaluations = 0;  ///< all evaluations so far, local search included
  std::size_t front_size = 0;
  double coverage = -1.0;  ///< eq. 5.16 of this front by the previous one; -1 where not computed
};

struct RunControl {
  std::uint64_t seed = 1;
  std::size_t max_generations = 22;   ///< Table 5.1; 0 = no generation limit
  std::uint64_t max_evaluations = 0;  ///< evaluation budget; 0 = none. Batches are cut at the budget.
  /// Simulation budget: distinct decision points evaluated (on the decision grid), the real cost
  /// of an expensive problem whose repeated points are served from a cache; 0 = none. Batches
  /// are cut before the first new point beyond it (repeats of simulated points still pass).
  std::uint64_t max_simulations = 0;
  // At least one of the three must be set (the coverage rule alone need never fire).
  /// Coverage rule (§5.1.6): stop after this many successive values of eq. 5.16 above the
  /// threshold (thesis: 2 over 0.96); 0 = off. Values are taken from generation 2 on.
  std::size_t coverage_successive = 0;
  double coverage_threshold = 0.96;
  /// Decision grid: empty = continuous; one value = the step for every variable; else one
  /// step per variable (0 = that variable continuous). Values are rounded from the lower bound
  /// (the thesis uses whole milliseconds).
  Vector decision_step;
  bool record_history = true;
  std::function<void(const Progress&)> on_generation;  ///< called after every generation
  void validate(std::size_t dimension) const;          ///< throws std::invalid_argument
};

struct GenerationRecord {
  std::size_t generation = 0;
  std::uint64_t evaluations = 0;
  double coverage = -1.0;
  std::vector<Individual> front;
};

struct MooResult {
  std::string algorithm;
  std::vector<Individual> front;  ///< final non-dominated set: Pareto set (x) and front (f)
  std::vector<GenerationRecord> history;
  std::uint64_t evaluations = 0;
  std::uint64_t simulations = 0;               ///< distinct decision points among the evaluations
  std::size_t generations = 0;                 ///< completed generations after the initial population
  std::size_t failures = 0;                    ///< evaluations scored as failed (worst objectives)
  std::uint64_t local_search_evaluations = 0;  ///< part of `evaluations` spent in local search
  /// "generation limit", "evaluation budget", "simulation budget", "coverage rule" or "no new
  /// points" (a generation evaluated nothing: its offspring were all in the population already)
  std::string stop_reason;
};

/// x clipped to the box and rounded to the decision grid (step[j] <= 0: continuous; step has
/// one entry per variable): where every evaluated point of a run lies.
Vector snap_to_decision_grid(Vector x, const Bounds& bounds, const Vector& step);

class RunContext {
 public:
  RunContext(BatchEvaluator& evaluator, const RunControl& control, std::string algorithm);

  const Bounds& bounds() const { return bounds_; }
  std::size_t dimension() const { return bounds_.lower.size(); }
  Random& rng() { return rng_; }
  std::uint64_t evaluations() const { return evaluations_; }
  std::uint64_t simulations() const { return simulated_.size(); }
  bool budget_exhausted() const;
  /// The generation being built (1 for the first offspring generation).
  std::size_t generation() const { return generation_ + 1; }
  /// G/Gmax for generation-dependent schedules (eq. 5.14-5.15); evaluations/budget when
  /// there is no generation limit, simulations/budget with only a simulation budget. Clamped
  /// to [0, 1].
  double progress() const;
  /// The running minimum of every objective over all evaluations (z* of eq. 5.9).
  const Vector& ideal() const { return ideal_; }

  /// Clipped to the bounds and rounded to the decision grid (snap_to_decision_grid).
  Vector prepare(Vector x) const;
  /// Prepares and evaluates xs in order, as many as the budgets allow (a prefix of xs).
  std::vector<Individual> evaluate(const std::vector<Vector>& xs);
  /// A uniformly random point of the box (prepared, not evaluated).
  Vector random_point();
  /// n of them (the initial population, step 1 of §5.1.2).
  std::vector<Vector> random_points(std::size_t n);

  /// Records the front of the generation just completed (0 = initial population), reports
  /// progress, and says whether the run must stop (generation limit, budget, coverage rule).
  bool end_generation(const std::vector<Individual>& front);
  MooResult finish(std::vector<Individual> front) const;

 private:
  BatchEvaluator& evaluator_;
  RunControl control_;
  std::string algorithm_;
  Bounds bounds_;
  Vector step_;
  Random rng_;
  Vector ideal_;
  std::uint64_t evaluations_ = 0;
  std::uint64_t evaluations_at_last_generation_ = 0;
  std::set<Vector> simulated_;  ///< distinct prepared points evaluated
  std::size_t failures_ = 0;
  std::size_t generation_ = 0;  ///< last completed generation
  bool any_generation_ = false;
  std::vector<Individual> previous_front_;
  std::size_t coverage_streak_ = 0;
  std::vector<GenerationRecord> history_;
  std::string stop_reason_;
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_MOO_RUN_HPP
