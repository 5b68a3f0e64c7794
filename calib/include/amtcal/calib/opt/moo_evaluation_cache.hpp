// Memoized evaluations for runs whose evaluations are deterministic functions of x (the SiL
// shift restores the same snapshot every time): the cache maps each evaluated decision
// vector, exactly, to its Evaluation. CachedProblem puts it in front of a problem, so
//  * a repeated x (common on the whole-ms grid of the shift problem) is not simulated again;
//  * a resumed run replays the checkpointed evaluations from the cache and continues with
//    real ones: the algorithm sees the same results in the same order and, with the same
//    seed, follows the same path as an uninterrupted run (docs/MOO.md, "optimize job").
// The algorithm's own evaluation count (RunContext) is unaffected: a cached answer still
// counts as an evaluation of the run; `simulations()` counts what the problem really ran.
#ifndef AMTCAL_CALIB_OPT_MOO_EVALUATION_CACHE_HPP
#define AMTCAL_CALIB_OPT_MOO_EVALUATION_CACHE_HPP

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// Thread-safe map x -> Evaluation (exact comparison of x).
class EvaluationCache {
 public:
  std::optional<Evaluation> find(const Vector& x) const;
  /// Keeps the first Evaluation stored for x.
  void insert(const Vector& x, const Evaluation& e);
  /// Every entry, ordered by x (a deterministic order for checkpoint files).
  std::vector<std::pair<Vector, Evaluation>> entries() const;
  std::size_t size() const;
  std::uint64_t hits() const;         ///< answers given from the cache
  std::uint64_t simulations() const;  ///< evaluations the wrapped problem really ran

 private:
  friend class CachingEvaluator;
  void count_hit();
  void count_simulation();

  mutable std::mutex mutex_;
  std::map<Vector, Evaluation> map_;
  std::uint64_t hits_ = 0;
  std::uint64_t simulations_ = 0;
};

/// `inner` behind `cache`; both must outlive it. Exceptions of the inner evaluator are not
/// cached (the batch evaluator scores them as failures; a replay re-runs them).
class CachedProblem : public Problem {
 public:
  CachedProblem(const Problem& inner, EvaluationCache& cache) : inner_(inner), cache_(cache) {}
  std::string name() const override { return inner_.name(); }
  Bounds bounds() const override { return inner_.bounds(); }
  std::size_t objective_count() const override { return inner_.objective_count(); }
  Vector worst_objectives() const override { return inner_.worst_objectives(); }
  std::unique_ptr<Evaluator> make_evaluator() const override;

 private:
  const Problem& inner_;
  EvaluationCache& cache_;
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_MOO_EVALUATION_CACHE_HPP
