// The CVODE wrapper on a stiff linear system with a known solution x(t) = V exp(L t) V^-1 x0,
// with both linear solvers, and its root finding on a known crossing time.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "amtcal/plant/sundials_integrator.hpp"

using namespace amtcal::plant;

namespace {
struct LinearSystem final : OdeSystem {
  Eigen::Matrix3d a;
  int rhs(double, const double* x, double* d) override {
    Eigen::Map<Eigen::Vector3d> out(d);
    out = a * Eigen::Map<const Eigen::Vector3d>(x);
    return 0;
  }
  void roots(double, const double* x, double* g) override { g[0] = x[0] - 0.5; }  // first state falls through 0.5
};

Eigen::Matrix3d similarity() {
  Eigen::Matrix3d v;
  v << 1.0, 2.0, 0.5, -1.0, 0.3, 1.0, 0.2, -0.7, 1.5;  // mixes the modes, so the Jacobian is full
  return v;
}
}  // namespace

TEST(SundialsIntegrator, StiffLinearSystemMatchesTheMatrixExponentialWithBothLinearSolvers) {
  const Eigen::Matrix3d v = similarity();
  const Eigen::Vector3d lambda(-1.0, -30.0, -3000.0);  // stiffness ratio 3000
  LinearSystem sys;
  sys.a = v * lambda.asDiagonal() * v.inverse();
  const Eigen::Vector3d x0(1.0, 0.5, -0.2);
  for (auto solver :
       {IntegratorOptions::LinearSolver::BlockTriangularLu, IntegratorOptions::LinearSolver::SundialsDense}) {
    IntegratorOptions o;
    o.absolute_tolerance = Eigen::Vector3d::Constant(1e-8);
    o.relative_tolerance = 1e-6;
    o.linear_solver = solver;
    SundialsIntegrator integ(sys, x0, 0.0, o);
    for (double t : {0.01, 0.1, 0.5, 1.0}) {
      const IntegratorStep step = integ.advance_to(t);
      ASSERT_EQ(step.kind, IntegratorStep::Kind::ReachedStop) << step.message;
      const Eigen::Vector3d exact = v * (lambda * t).array().exp().matrix().asDiagonal() * v.inverse() * x0;
      const Eigen::Vector3d got = integ.state();
      EXPECT_LT((got - exact).norm(), 1e-4 * exact.norm() + 1e-7) << "t = " << t;
    }
    EXPECT_GT(integ.stats().steps, 10);
    EXPECT_GT(integ.stats().linear_solver_setups, 0);
  }
}

namespace {
// x(t) = x0 e^-t: x0 = 1 crosses 0.5 at ln 2; then on to t = 2 after a re-initialization.
void expect_root_at_ln2_and_continue(IntegrationMethod method) {
  LinearSystem sys;
  sys.a = -Eigen::Matrix3d::Identity();
  IntegratorOptions o;
  o.method = method;
  o.absolute_tolerance = Eigen::Vector3d::Constant(1e-10);
  o.relative_tolerance = 1e-8;
  o.root_count = 1;
  SundialsIntegrator integ(sys, Eigen::Vector3d(1.0, 0.0, 0.0), 0.0, o);
  const IntegratorStep step = integ.advance_to(2.0);
  ASSERT_EQ(step.kind, IntegratorStep::Kind::Root);
  EXPECT_NEAR(step.t_s, std::log(2.0), 1e-6);
  EXPECT_EQ(integ.roots_found()[0], -1);
  integ.reinit(step.t_s, Eigen::VectorXd(integ.state()));
  EXPECT_EQ(integ.advance_to(2.0).kind, IntegratorStep::Kind::ReachedStop);
  EXPECT_NEAR(integ.state()[0], std::exp(-2.0), 1e-6);
  EXPECT_EQ(integ.stats().reinits, 1);
}
}  // namespace

TEST(SundialsIntegrator, StopsAtARootAndReportsItsDirection) {
  expect_root_at_ln2_and_continue(IntegrationMethod::CvodeBdf);
}

namespace {
// x0' = -x0 alone; (x1, x2) a stiff coupled pair: the Jacobian is block diagonal.
struct BlockSystem final : OdeSystem {
  bool declare_true_structure = true;
  int rhs(double, const double* x, double* d) override {
    d[0] = -x[0];
    d[1] = -1000.0 * x[1] + 10.0 * x[2];
    d[2] = 5.0 * x[1] - 2.0 * x[2];
    return 0;
  }
  void roots(double, const double*, double* g) override { g[0] = 1.0; }
  std::vector<unsigned char> jacobian_structure() const override {
    if (declare_true_structure) return {1, 0, 0, 0, 1, 1, 0, 1, 1};  // column-major
    return {1, 0, 0, 0, 1, 0, 0, 0, 1};                              // wrong: claims x1 and x2 are decoupled
  }
};

struct BlockRun {
  Eigen::Vector3d x;
  SolverStats stats;
};

BlockRun run_block_system(bool coloured, bool true_structure) {
  BlockSystem sys;
  sys.declare_true_structure = true_structure;
  IntegratorOptions o;
  o.absolute_tolerance = Eigen::Vector3d::Constant(1e-9);
  o.relative_tolerance = 1e-6;
  o.coloured_jacobian = coloured;
  SundialsIntegrator integ(sys, Eigen::Vector3d(1.0, 1.0, -1.0), 0.0, o);
  EXPECT_EQ(integ.advance_to(1.0).kind, IntegratorStep::Kind::ReachedStop);
  return {integ.state(), integ.stats()};
}
}  // namespace

TEST(SundialsIntegrator, ColouredJacobianOfADeclaredStructureEqualsTheDenseOneWithFewerEvaluations) {
  const BlockRun dense = run_block_system(false, true);
  const BlockRun coloured = run_block_system(true, true);
  // Columns 0 and 1 share no row: two evaluations per Jacobian instead of three, and since no
  // row reads both perturbed states every difference quotient is the same number.
  EXPECT_EQ(coloured.stats.jacobian_colours, 2);
  EXPECT_EQ(coloured.stats.jacobian_structure_violations, 0);
  EXPECT_EQ(coloured.x, dense.x);
  EXPECT_EQ(coloured.stats.steps, dense.stats.steps);
  EXPECT_GT(coloured.stats.jacobian_evaluations, 1);
  EXPECT_LT(coloured.stats.rhs_evaluations, dense.stats.rhs_evaluations);
}

TEST(SundialsIntegrator, AWrongDeclaredStructureIsDetectedAndTheJacobiansStayDense) {
  const BlockRun dense = run_block_system(false, true);
  const BlockRun wrong = run_block_system(true, false);
  // Every Jacobian is dense (and finds the violation again): the very same run as without colouring.
  EXPECT_EQ(wrong.stats.jacobian_structure_violations, dense.stats.jacobian_evaluations);
  EXPECT_EQ(wrong.stats.rhs_evaluations, dense.stats.rhs_evaluations);
  EXPECT_EQ(wrong.x, dense.x);
}

TEST(SundialsIntegrator, EsdirkMatchesTheMatrixExponentialAndFindsTheRoot) {
  const Eigen::Matrix3d v = similarity();
  const Eigen::Vector3d lambda(-1.0, -30.0, -3000.0);
  LinearSystem sys;
  sys.a = v * lambda.asDiagonal() * v.inverse();
  const Eigen::Vector3d x0(1.0, 0.5, -0.2);
  IntegratorOptions o;
  o.method = IntegrationMethod::ArkodeDirk;
  o.absolute_tolerance = Eigen::Vector3d::Constant(1e-8);
  o.relative_tolerance = 1e-6;
  SundialsIntegrator integ(sys, x0, 0.0, o);
  for (double t : {0.01, 0.1, 0.5, 1.0}) {
    const IntegratorStep step = integ.advance_to(t);
    ASSERT_EQ(step.kind, IntegratorStep::Kind::ReachedStop) << step.message;
    EXPECT_EQ(step.t_s, t);  // the stop time is hit exactly
    const Eigen::Vector3d exact = v * (lambda * t).array().exp().matrix().asDiagonal() * v.inverse() * x0;
    EXPECT_LT((Eigen::Vector3d(integ.state()) - exact).norm(), 1e-4 * exact.norm() + 1e-7) << "t = " << t;
  }
  // An L-stable one-step method takes steps set by the slow modes once the fast one has decayed.
  EXPECT_LT(integ.stats().steps, 400);
  expect_root_at_ln2_and_continue(IntegrationMethod::ArkodeDirk);
}

namespace {
// A first-order lag driven by a voltage that changes every millisecond (like a PCV coil on the
// TCU's power stage): x' = (u(t) - x) / tau with u held over each ms.
struct HeldInputLag final : OdeSystem {
  double u = 0.0;
  int rhs(double, const double* x, double* d) override {
    d[0] = (u - x[0]) / 2e-3;
    d[1] = x[0];
    return 0;
  }
  void roots(double, const double*, double*) override {}
};

double held_input(int k) { return (k % 3 == 0 ? 10.0 : 0.0) + 0.5 * static_cast<double>(k % 7); }

// Runs 40 ms from x = 0, re-initializing once at 20 ms; returns the state.
Eigen::Vector2d run_held_input(SundialsIntegrator& integ, HeldInputLag& sys) {
  integ.reinit(0.0, Eigen::Vector2d::Zero());
  for (int k = 0; k < 40; ++k) {
    sys.u = held_input(k);
    EXPECT_EQ(integ.advance_to(1e-3 * (k + 1)).kind, IntegratorStep::Kind::ReachedStop);
    if (k == 19) integ.reinit(integ.time_s(), Eigen::VectorXd(integ.state()));
  }
  return integ.state();
}
}  // namespace

TEST(SundialsIntegrator, EsdirkFollowsHeldInputsExactlyEnoughAndRepeatsBitForBitAfterReinit) {
  HeldInputLag sys;
  IntegratorOptions o;
  o.method = IntegrationMethod::ArkodeDirk;
  o.absolute_tolerance = Eigen::Vector2d::Constant(1e-6);
  o.relative_tolerance = 1e-4;
  SundialsIntegrator integ(sys, Eigen::Vector2d::Zero(), 0.0, o);
  const Eigen::Vector2d first = run_held_input(integ, sys);
  // Exact solution: over each ms x relaxes towards u with e^(-dt/tau); its integral likewise.
  double x = 0.0, integral = 0.0;
  const double a = std::exp(-1e-3 / 2e-3);
  for (int k = 0; k < 40; ++k) {
    const double u = held_input(k);
    integral += u * 1e-3 + (x - u) * 2e-3 * (1.0 - a);
    x = u + (x - u) * a;
  }
  EXPECT_NEAR(first[0], x, 1e-3 * 10.0);
  EXPECT_NEAR(first[1], integral, 1e-4 * std::abs(integral) + 1e-6);
  // A second run from the same initial state after everything the first did: bit-identical
  // (a re-initialization keeps no step-size, Jacobian or convergence history).
  const Eigen::Vector2d second = run_held_input(integ, sys);
  EXPECT_EQ(second, first);
}
