// The shift problem for the optimizers: p = (t1, t2, t3) in [75, 250] ms -> (D, tsyn).
#include <gtest/gtest.h>

#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/problems/shift_problem.hpp"

using namespace amtcal::calib;
using namespace amtcal::calib::opt;

TEST(ShiftProblem, BoundsObjectivesAndIdenticalResultsOnOneAndTwoThreads) {
  const ShiftProblem problem(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{}, SyncShiftRun{});
  EXPECT_EQ(problem.dimension(), 3U);
  EXPECT_EQ(problem.objective_count(), 2U);
  EXPECT_EQ(problem.bounds().lower, Vector(3, 75.0));
  EXPECT_EQ(problem.bounds().upper, Vector(3, 250.0));
  // Sport and middle picks, and a vector the TCU's trajectory refuses (t3 above 2000 ms): the
  // evaluation fails and is scored, the batch goes on.
  const std::vector<Vector> xs{{76, 84, 82}, {92, 182, 84}, {100, 80, 5000}};
  BatchEvaluator one(problem, 1), two(problem, 2);
  const std::vector<Evaluation> a = one.evaluate(xs);
  const std::vector<Evaluation> b = two.evaluate(xs);
  ASSERT_EQ(a.size(), 3U);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    EXPECT_EQ(a[i].ok, b[i].ok) << i;
    EXPECT_EQ(a[i].objectives, b[i].objectives) << i;
  }
  ASSERT_TRUE(a[0].ok) << a[0].failure;
  ASSERT_TRUE(a[1].ok) << a[1].failure;
  // The objectives are the criteria of the same shift run on a bench directly: (D, tsyn in ms).
  SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  for (std::size_t i = 0; i < 2; ++i) {
    SyncShiftRun run;
    run.t1_ms = xs[i][0];
    run.t2_ms = xs[i][1];
    run.t3_ms = xs[i][2];
    const SyncShiftResult r = bench.run(run);
    ASSERT_TRUE(r.completed(2)) << r.failure(2);
    EXPECT_EQ(a[i].objectives[0], r.criteria.D_m_s3) << i;
    EXPECT_EQ(a[i].objectives[1], r.criteria.tsyn_ms) << i;
    // tsyn: no longer than the commanded trajectory, and at least its t1 (ring contact) plus the
    // part of t3 the sleeve needs to reach the engaged window.
    EXPECT_LE(a[i].objectives[1], xs[i][0] + xs[i][1] + xs[i][2]) << i;
    EXPECT_GT(a[i].objectives[1], xs[i][0] + 0.5 * xs[i][2]) << i;
  }
  EXPECT_GT(a[0].objectives[0], 0.0);
  // The failed shift is scored, with its cause kept.
  EXPECT_FALSE(a[2].ok);
  EXPECT_EQ(a[2].objectives, problem.worst_objectives());
  ASSERT_EQ(one.failures().size(), 1U);
  EXPECT_NE(one.failures()[0].cause.find("[1, 2000] ms"), std::string::npos) << one.failures()[0].cause;
  // A second evaluation of the same x by the same evaluator is identical (restored snapshot).
  EXPECT_EQ(one.evaluate_one(xs[0]).objectives, a[0].objectives);
}
