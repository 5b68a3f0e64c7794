// Parallel evaluation of a batch of decision vectors on a fixed pool of worker threads,
// each worker with its own Evaluator (thesis's SiL evaluations are independent). Results are
// stored by index, so they are identical whatever the thread count or the scheduling, as
// long as each evaluation is a deterministic function of its decision vector.
#ifndef AMTCAL_CALIB_OPT_BATCH_EVALUATOR_HPP
#define AMTCAL_CALIB_OPT_BATCH_EVALUATOR_HPP

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

struct FailureRecord {
  std::uint64_t evaluation_index;  ///< position in the job's evaluation sequence (0-based)
  Vector x;
  std::string cause;
};

class BatchEvaluator {
 public:
  /// threads = 0 means one per hardware thread. The problem must outlive the evaluator.
  BatchEvaluator(const Problem& problem, unsigned threads);
  ~BatchEvaluator();
  BatchEvaluator(const BatchEvaluator&) = delete;
  BatchEvaluator& operator=(const BatchEvaluator&) = delete;

  /// Evaluates every x; failures (exceptions, non-finite or wrongly sized objectives) are
  /// scored with problem.worst_objectives() and recorded. Bounds are not enforced here.
  std::vector<Evaluation> evaluate(const std::vector<Vector>& xs);
  Evaluation evaluate_one(const Vector& x);

  const Problem& problem() const { return problem_; }
  unsigned thread_count() const { return static_cast<unsigned>(evaluators_.size()); }
  std::uint64_t evaluation_count() const { return evaluations_; }
  const std::vector<FailureRecord>& failures() const { return failures_; }

 private:
  void worker_loop(std::size_t worker);
  Evaluation guarded_evaluate(Evaluator& e, const Vector& x) const;

  const Problem& problem_;
  std::vector<std::unique_ptr<Evaluator>> evaluators_;
  std::vector<std::thread> workers_;

  // The current batch, shared with the workers under mutex_.
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  const std::vector<Vector>* batch_ = nullptr;
  std::vector<Evaluation>* results_ = nullptr;
  std::size_t next_ = 0;
  std::size_t finished_ = 0;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;

  std::uint64_t evaluations_ = 0;
  std::vector<FailureRecord> failures_;
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_BATCH_EVALUATOR_HPP
