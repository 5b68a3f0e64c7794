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
  // tsyn objective is the evaluated tsyn in ms, close to the commanded sum.
  EXPECT_NEAR(a[0].objectives[1], 242.0, 0.12 * 242.0);
  EXPECT_NEAR(a[1].objectives[1], 358.0, 0.12 * 358.0);
  EXPECT_GT(a[0].objectives[0], 0.0);
  // The failed shift is scored, with its cause kept.
  EXPECT_FALSE(a[2].ok);
  EXPECT_EQ(a[2].objectives, problem.worst_objectives());
  ASSERT_EQ(one.failures().size(), 1U);
  EXPECT_NE(one.failures()[0].cause.find("[1, 2000] ms"), std::string::npos) << one.failures()[0].cause;
  // A second evaluation of the same x by the same evaluator is identical (restored snapshot).
  EXPECT_EQ(one.evaluate_one(xs[0]).objectives, a[0].objectives);
}
