#include "amtcal/calib/opt/moo_evaluation_cache.hpp"

namespace amtcal::calib::opt {

std::optional<Evaluation> EvaluationCache::find(const Vector& x) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = map_.find(x);
  if (it == map_.end()) return std::nullopt;
  return it->second;
}

void EvaluationCache::insert(const Vector& x, const Evaluation& e) {
  const std::lock_guard<std::mutex> lock(mutex_);
  map_.emplace(x, e);
}

std::vector<std::pair<Vector, Evaluation>> EvaluationCache::entries() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return {map_.begin(), map_.end()};
}

std::size_t EvaluationCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return map_.size();
}

std::uint64_t EvaluationCache::hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

std::uint64_t EvaluationCache::simulations() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return simulations_;
}

void EvaluationCache::count_hit() {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++hits_;
}

void EvaluationCache::count_simulation() {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++simulations_;
}

class CachingEvaluator : public Evaluator {
 public:
  CachingEvaluator(std::unique_ptr<Evaluator> inner, EvaluationCache& cache)
      : inner_(std::move(inner)), cache_(cache) {}

  Evaluation evaluate(const Vector& x) override {
    if (std::optional<Evaluation> hit = cache_.find(x)) {
      cache_.count_hit();
      return *hit;
    }
    cache_.count_simulation();
    Evaluation e = inner_->evaluate(x);
    cache_.insert(x, e);
    return e;
  }

 private:
  std::unique_ptr<Evaluator> inner_;
  EvaluationCache& cache_;
};

std::unique_ptr<Evaluator> CachedProblem::make_evaluator() const {
  return std::make_unique<CachingEvaluator>(inner_.make_evaluator(), cache_);
}

}  // namespace amtcal::calib::opt
