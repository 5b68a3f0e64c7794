// The CVODE wrapper on a stiff linear system with a known solution x(t) = V exp(L t) V^-1 x0,
// with both linear solvers, and its root finding on a known crossing time.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "amtcal/plant/cvode_integrator.hpp"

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

TEST(CvodeIntegrator, StiffLinearSystemMatchesTheMatrixExponentialWithBothLinearSolvers) {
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
    CvodeIntegrator integ(sys, x0, 0.0, o);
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

TEST(CvodeIntegrator, StopsAtARootAndReportsItsDirection) {
  LinearSystem sys;
  sys.a = -Eigen::Matrix3d::Identity();  // x(t) = x0 e^-t: x0 = 1 crosses 0.5 at ln 2
  IntegratorOptions o;
  o.absolute_tolerance = Eigen::Vector3d::Constant(1e-10);
  o.relative_tolerance = 1e-8;
  o.root_count = 1;
  CvodeIntegrator integ(sys, Eigen::Vector3d(1.0, 0.0, 0.0), 0.0, o);
  const IntegratorStep step = integ.advance_to(2.0);
  ASSERT_EQ(step.kind, IntegratorStep::Kind::Root);
  EXPECT_NEAR(step.t_s, std::log(2.0), 1e-6);
  EXPECT_EQ(integ.roots_found()[0], -1);
  integ.reinit(step.t_s, Eigen::VectorXd(integ.state()));
  EXPECT_EQ(integ.advance_to(2.0).kind, IntegratorStep::Kind::ReachedStop);
  EXPECT_EQ(integ.stats().reinits, 1);
}
