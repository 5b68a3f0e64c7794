#include "amtcal/calib/opt/batch_evaluator.hpp"

#include <cmath>
#include <exception>

namespace amtcal::calib::opt {

BatchEvaluator::BatchEvaluator(const Problem& problem, unsigned threads) : problem_(problem) {
  if (threads == 0) threads = std::max(1U, std::thread::hardware_concurrency());
  for (unsigned i = 0; i < threads; ++i) evaluators_.push_back(problem_.make_evaluator());
  // One thread evaluates in the caller's thread; more start a pool.
  if (threads > 1) {
    for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
  }
}

BatchEvaluator::~BatchEvaluator() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : workers_) t.join();
}

Evaluation BatchEvaluator::guarded_evaluate(Evaluator& e, const Vector& x) const {
  Evaluation r;
  try {
    r = e.evaluate(x);
  } catch (const std::exception& ex) {
    r.ok = false;
    r.failure = std::string("exception: ") + ex.what();
  } catch (...) {
    r.ok = false;
    r.failure = "unknown exception";
  }
  if (r.ok) {
    if (r.objectives.size() != problem_.objective_count()) {
      r.ok = false;
      r.failure = "evaluator returned " + std::to_string(r.objectives.size()) + " objectives, the problem has " +
                  std::to_string(problem_.objective_count());
    } else {
      for (double f : r.objectives) {
        if (!std::isfinite(f)) {
          r.ok = false;
          r.failure = "non-finite objective";
          break;
        }
      }
    }
  }
  if (!r.ok) r.objectives = problem_.worst_objectives();
  return r;
}

void BatchEvaluator::worker_loop(std::size_t worker) {
  std::uint64_t seen_generation = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [&] { return stopping_ || generation_ != seen_generation; });
    if (stopping_) return;
    seen_generation = generation_;
    // A worker that wakes only after the others finished the batch finds it already gone.
    while (batch_ != nullptr && next_ < batch_->size()) {
      const std::size_t i = next_++;
      const Vector& x = (*batch_)[i];
      lock.unlock();
      Evaluation r = guarded_evaluate(*evaluators_[worker], x);
      lock.lock();
      (*results_)[i] = std::move(r);
      if (++finished_ == batch_->size()) work_done_.notify_one();
    }
  }
}

std::vector<Evaluation> BatchEvaluator::evaluate(const std::vector<Vector>& xs) {
  std::vector<Evaluation> results(xs.size());
  if (xs.empty()) return results;
  if (workers_.empty()) {
    for (std::size_t i = 0; i < xs.size(); ++i) results[i] = guarded_evaluate(*evaluators_[0], xs[i]);
  } else {
    std::unique_lock<std::mutex> lock(mutex_);
    batch_ = &xs;
    results_ = &results;
    next_ = 0;
    finished_ = 0;
    ++generation_;
    work_ready_.notify_all();
    work_done_.wait(lock, [&] { return finished_ == xs.size(); });
    batch_ = nullptr;
    results_ = nullptr;
  }
  // Bookkeeping in index order, so the failure log is identical for any thread count.
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!results[i].ok) failures_.push_back({evaluations_ + i, xs[i], results[i].failure});
  }
  evaluations_ += xs.size();
  return results;
}

Evaluation BatchEvaluator::evaluate_one(const Vector& x) { return evaluate(std::vector<Vector>{x}).front(); }

namespace {
class FunctionEvaluator : public Evaluator {
 public:
  explicit FunctionEvaluator(FunctionProblem::Function f) : f_(f) {}
  Evaluation evaluate(const Vector& x) override { return Evaluation{f_(x), true, {}}; }

 private:
  FunctionProblem::Function f_;
};
}  // namespace

std::unique_ptr<Evaluator> FunctionProblem::make_evaluator() const { return std::make_unique<FunctionEvaluator>(f_); }

}  // namespace amtcal::calib::opt
