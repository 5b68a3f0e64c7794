#include "amtcal/calib/opt/moo_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "amtcal/calib/opt/coverage_metric.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"

namespace amtcal::calib::opt {

void RunControl::validate(std::size_t dimension) const {
  // The coverage rule alone need never fire, so a run always has a generation or evaluation bound.
  if (max_generations == 0 && max_evaluations == 0 && max_simulations == 0) {
    throw std::invalid_argument(
        "run control: set max_generations, max_evaluations or max_simulations (>= 1), or several");
  }
  if (!(coverage_threshold >= 0.0 && coverage_threshold <= 1.0)) {
    throw std::invalid_argument("run control: coverage_threshold must be in [0, 1]");
  }
  if (!decision_step.empty() && decision_step.size() != 1 && decision_step.size() != dimension) {
    throw std::invalid_argument("run control: decision_step must have 0, 1 or " + std::to_string(dimension) +
                                " entries, has " + std::to_string(decision_step.size()));
  }
  for (double s : decision_step) {
    if (!(s >= 0.0) || !std::isfinite(s)) throw std::invalid_argument("run control: decision_step must be >= 0");
  }
}

RunContext::RunContext(BatchEvaluator& evaluator, const RunControl& control, std::string algorithm)
    : evaluator_(evaluator),
      control_(control),
      algorithm_(std::move(algorithm)),
      bounds_(evaluator.problem().bounds()),
      rng_(control.seed),
      ideal_(evaluator.problem().objective_count(), std::numeric_limits<double>::infinity()) {
  control_.validate(dimension());
  for (std::size_t j = 0; j < dimension(); ++j) {
    if (!(bounds_.lower[j] <= bounds_.upper[j])) {
      throw std::invalid_argument(evaluator.problem().name() + ": lower bound above upper bound for variable " +
                                  std::to_string(j));
    }
  }
  step_.assign(dimension(), 0.0);
  if (control_.decision_step.size() == 1) step_.assign(dimension(), control_.decision_step[0]);
  if (control_.decision_step.size() == dimension()) step_ = control_.decision_step;
}

bool RunContext::budget_exhausted() const {
  return (control_.max_evaluations != 0 && evaluations_ >= control_.max_evaluations) ||
         (control_.max_simulations != 0 && simulations() >= control_.max_simulations);
}

double RunContext::progress() const {
  double p = 0.0;
  if (control_.max_generations != 0) {
    p = static_cast<double>(generation()) / static_cast<double>(control_.max_generations);
  } else if (control_.max_evaluations != 0) {
    p = static_cast<double>(evaluations_) / static_cast<double>(control_.max_evaluations);
  } else if (control_.max_simulations != 0) {
    p = static_cast<double>(simulations()) / static_cast<double>(control_.max_simulations);
  }
  return std::clamp(p, 0.0, 1.0);
}

Vector snap_to_decision_grid(Vector x, const Bounds& bounds, const Vector& step) {
  clip_to_bounds(x, bounds);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double s = step[j];
    if (s <= 0.0) continue;
    // The point is lower + k s for a whole k of the box; computing it from k alone makes the
    // snap idempotent (a snapped point snaps to itself, bit for bit), which resumed state relies on.
    const double lo = bounds.lower[j];
    double k = std::min(std::round((x[j] - lo) / s), std::floor((bounds.upper[j] - lo) / s));
    if (lo + k * s > bounds.upper[j]) k -= 1.0;  // the grid need not end on the upper bound
    x[j] = lo + std::max(k, 0.0) * s;
  }
  return x;
}

Vector RunContext::prepare(Vector x) const { return snap_to_decision_grid(std::move(x), bounds_, step_); }

std::vector<Individual> RunContext::evaluate(const std::vector<Vector>& xs) {
  std::size_t n = xs.size();
  if (control_.max_evaluations != 0) {
    const std::uint64_t left = control_.max_evaluations - std::min(control_.max_evaluations, evaluations_);
    n = static_cast<std::size_t>(std::min<std::uint64_t>(n, left));
  }
  std::vector<Vector> batch;
  batch.reserve(n);
  std::uint64_t simulations = simulated_.size();
  for (std::size_t i = 0; i < n; ++i) {
    Vector x = prepare(xs[i]);
    if (control_.max_simulations != 0 && simulated_.count(x) == 0 &&
        std::find(batch.begin(), batch.end(), x) == batch.end()) {
      if (simulations >= control_.max_simulations) break;
      ++simulations;
    }
    batch.push_back(std::move(x));
  }
  n = batch.size();
  const std::vector<Evaluation> results = evaluator_.evaluate(batch);
  std::vector<Individual> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!results[i].ok) ++failures_;
    for (std::size_t k = 0; k < ideal_.size(); ++k) ideal_[k] = std::min(ideal_[k], results[i].objectives[k]);
    simulated_.insert(batch[i]);
    out.push_back({std::move(batch[i]), results[i].objectives});
  }
  evaluations_ += n;
  return out;
}

Vector RunContext::random_point() {
  Vector x(dimension());
  for (std::size_t j = 0; j < x.size(); ++j) x[j] = rng_.uniform(bounds_.lower[j], bounds_.upper[j]);
  return prepare(x);
}

std::vector<Vector> RunContext::random_points(std::size_t n) {
  std::vector<Vector> xs;
  xs.reserve(n);
  for (std::size_t i = 0; i < n; ++i) xs.push_back(random_point());
  return xs;
}

bool RunContext::end_generation(const std::vector<Individual>& front) {
  if (any_generation_) ++generation_;
  any_generation_ = true;
  double cov = -1.0;
  // §5.1.6: the first front is selected from random individuals, so comparisons start with
  // generation 2 (its front against generation 1's).
  if (generation_ >= 2) {
    cov = coverage(objectives_of(previous_front_), objectives_of(front));
    coverage_streak_ = cov > control_.coverage_threshold ? coverage_streak_ + 1 : 0;
  }
  previous_front_ = front;
  if (control_.record_history) history_.push_back({generation_, evaluations_, cov, front});
  if (control_.on_generation) control_.on_generation({algorithm_, generation_, evaluations_, front.size(), cov});
  const bool evaluated_nothing = generation_ >= 1 && evaluations_ == evaluations_at_last_generation_;
  evaluations_at_last_generation_ = evaluations_;
  if (control_.coverage_successive != 0 && coverage_streak_ >= control_.coverage_successive) {
    stop_reason_ = "coverage rule";
  } else if (evaluated_nothing) {
    // Every child was a point already in the population (a small grid the population covers):
    // further generations would change nothing, and without a generation limit never end.
    stop_reason_ = "no new points";
  } else if (control_.max_evaluations != 0 && evaluations_ >= control_.max_evaluations) {
    stop_reason_ = "evaluation budget";
  } else if (control_.max_simulations != 0 && simulations() >= control_.max_simulations) {
    stop_reason_ = "simulation budget";
  } else if (control_.max_generations != 0 && generation_ >= control_.max_generations) {
    stop_reason_ = "generation limit";
  }
  return !stop_reason_.empty();
}

MooResult RunContext::finish(std::vector<Individual> front) const {
  MooResult r;
  r.algorithm = algorithm_;
  r.front = std::move(front);
  r.history = history_;
  r.evaluations = evaluations_;
  r.simulations = simulations();
  r.generations = generation_;
  r.failures = failures_;
  r.stop_reason = stop_reason_;
  return r;
}

}  // namespace amtcal::calib::opt
