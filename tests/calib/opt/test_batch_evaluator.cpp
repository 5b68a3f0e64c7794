#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/random.hpp"

using namespace amtcal::calib::opt;

namespace {

// An evaluator with mutable state that detects being entered by two threads at once, and
// fails on purpose for some inputs (throws for x0 < -0.9, NaN for x0 > 0.9).
class StatefulEvaluator : public Evaluator {
 public:
  explicit StatefulEvaluator(std::atomic<int>& violations) : violations_(violations) {}
  Evaluation evaluate(const Vector& x) override {
    if (busy_.exchange(true)) ++violations_;
    double acc = 0.0;
    for (int k = 0; k < 2000; ++k) acc += std::sin(x[0] * k) / (1.0 + k);  // some work
    busy_ = false;
    if (x[0] < -0.9) throw std::runtime_error("simulated solver failure at t=0.42 s");
    if (x[0] > 0.9) return Evaluation{{std::nan(""), 0.0}, true, {}};
    return Evaluation{{x[0] * x[0] + acc * 1e-9, x[1]}, true, {}};
  }

 private:
  std::atomic<bool> busy_{false};
  std::atomic<int>& violations_;
};

class StatefulProblem : public Problem {
 public:
  std::string name() const override { return "stateful"; }
  Bounds bounds() const override { return {{-1.0, -1.0}, {1.0, 1.0}}; }
  std::size_t objective_count() const override { return 2; }
  std::unique_ptr<Evaluator> make_evaluator() const override { return std::make_unique<StatefulEvaluator>(violations); }
  Vector worst_objectives() const override { return {1e6, 1e6}; }
  mutable std::atomic<int> violations{0};
};

std::vector<Vector> random_batch(std::uint64_t seed, std::size_t n) {
  Random rng(seed);
  std::vector<Vector> xs(n);
  for (Vector& x : xs) x = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
  return xs;
}

}  // namespace

TEST(BatchEvaluator, ResultsAndFailureLogAreIdenticalForAnyThreadCount) {
  const std::vector<Vector> xs = random_batch(7, 257);
  std::vector<std::vector<Evaluation>> per_threads;
  std::vector<std::vector<FailureRecord>> logs;
  for (unsigned threads : {1U, 2U, 4U}) {
    StatefulProblem p;
    BatchEvaluator be(p, threads);
    EXPECT_EQ(be.thread_count(), threads);
    std::vector<Evaluation> all = be.evaluate(xs);
    const std::vector<Evaluation> second = be.evaluate(xs);  // the pool is reused
    all.insert(all.end(), second.begin(), second.end());
    EXPECT_EQ(be.evaluation_count(), 2 * xs.size());
    EXPECT_EQ(p.violations.load(), 0) << "an evaluator was used by two threads at once";
    per_threads.push_back(all);
    logs.push_back(be.failures());
  }
  for (std::size_t k = 1; k < per_threads.size(); ++k) {
    ASSERT_EQ(per_threads[k].size(), per_threads[0].size());
    for (std::size_t i = 0; i < per_threads[0].size(); ++i) {
      EXPECT_EQ(per_threads[k][i].objectives, per_threads[0][i].objectives) << i;
      EXPECT_EQ(per_threads[k][i].ok, per_threads[0][i].ok) << i;
    }
    ASSERT_EQ(logs[k].size(), logs[0].size());
    for (std::size_t i = 0; i < logs[0].size(); ++i) {
      EXPECT_EQ(logs[k][i].evaluation_index, logs[0][i].evaluation_index);
      EXPECT_EQ(logs[k][i].cause, logs[0][i].cause);
    }
  }
}

TEST(BatchEvaluator, FailuresAreScoredWithTheWorstObjectivesAndLogged) {
  StatefulProblem p;
  BatchEvaluator be(p, 2);
  const std::vector<Evaluation> r = be.evaluate({{-0.95, 0.0}, {0.5, 0.25}, {0.95, 0.0}});
  EXPECT_FALSE(r[0].ok);
  EXPECT_EQ(r[0].objectives, (Vector{1e6, 1e6}));
  EXPECT_NE(r[0].failure.find("simulated solver failure at t=0.42 s"), std::string::npos);
  EXPECT_TRUE(r[1].ok);
  EXPECT_NEAR(r[1].objectives[0], 0.25, 1e-6);
  EXPECT_FALSE(r[2].ok);
  EXPECT_EQ(r[2].failure, "non-finite objective");
  ASSERT_EQ(be.failures().size(), 2U);
  EXPECT_EQ(be.failures()[0].evaluation_index, 0U);
  EXPECT_EQ(be.failures()[1].evaluation_index, 2U);
  EXPECT_EQ(be.failures()[1].x, (Vector{0.95, 0.0}));
}

TEST(BatchEvaluator, FunctionProblemEvaluatesItsFunction) {
  const FunctionProblem sphere("sphere", {{-5, -5}, {5, 5}}, 1,
                               [](const Vector& x) { return Vector{x[0] * x[0] + x[1] * x[1]}; });
  BatchEvaluator be(sphere, 2);
  EXPECT_EQ(be.evaluate_one({3.0, 4.0}).objectives, (Vector{25.0}));
  EXPECT_EQ(sphere.dimension(), 2U);
}

TEST(Random, SameSeedSameSequenceAndSaneDistributions) {
  Random a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs = differs || (x != c.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_TRUE(differs);
  // Moments of 20,000 normals: mean 0 +- 5 sigma/sqrt(n), variance 1 +- 5 * sqrt(2/n).
  Random r(1);
  double sum = 0.0, sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sq / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  // below(n) stays in range and hits every value.
  std::vector<int> hits(7, 0);
  for (int i = 0; i < 7000; ++i) ++hits[r.below(7)];
  for (int h : hits) EXPECT_GT(h, 800);
}

TEST(BatchEvaluator, ManySmallBatchesOnMoreThreadsThanCores) {
  // A worker that wakes only after its batch is complete must not touch the finished batch
  // (it once dereferenced the cleared batch pointer). Small batches on 4 threads provoke it.
  const FunctionProblem square("square", {{-1.0}, {1.0}}, 1, [](const Vector& x) { return Vector{x[0] * x[0]}; });
  BatchEvaluator be(square, 4);
  double sum = 0.0;
  for (int b = 0; b < 3000; ++b) {
    const std::vector<Evaluation> r = be.evaluate({{0.5}, {-0.25}});
    sum += r[0].objectives[0] + r[1].objectives[0];
  }
  EXPECT_DOUBLE_EQ(sum, 3000 * (0.25 + 0.0625));
  EXPECT_EQ(be.evaluation_count(), 6000U);
  EXPECT_TRUE(be.failures().empty());
}
