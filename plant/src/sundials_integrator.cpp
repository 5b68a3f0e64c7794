#include "amtcal/plant/sundials_integrator.hpp"

#include <sunlinsol/sunlinsol_dense.h>

#include <cmath>
#include <stdexcept>

#include "block_lu_linear_solver.hpp"
#include "coloured_jacobian.hpp"
#include "eigen_kernels.hpp"
#include "integrator_backend.hpp"
#include "sundials_callbacks.hpp"
#include "sundials_support.hpp"

namespace amtcal::plant {

namespace {

void add_counters(SolverStats& to, const SolverStats& s) {
  to.steps += s.steps;
  to.rhs_evaluations += s.rhs_evaluations;
  to.jacobian_evaluations += s.jacobian_evaluations;
  to.linear_solver_setups += s.linear_solver_setups;
  to.nonlinear_iterations += s.nonlinear_iterations;
  to.error_test_failures += s.error_test_failures;
  to.convergence_failures += s.convergence_failures;
}

}  // namespace

// Every SUNDIALS object is owned here and destroyed in reverse order of creation (the backend's
// integrator memory first, the context last).
struct SundialsIntegrator::Impl {
  Impl(OdeSystem& system, int n_states, bool coloured) : n(n_states), jacobian(system, n_states, coloured) {}
  int n;
  ColouredJacobian jacobian;
  CallbackData callback_data;
  std::string last_message;
  UniqueSunContext ctx;
  UniqueNVector y, abstol, scratch, scratch2;
  UniqueSunMatrix jac;
  UniqueSunLinearSolver ls;
  std::unique_ptr<IntegratorBackend> backend;
};

SundialsIntegrator::SundialsIntegrator(OdeSystem& system, const Eigen::VectorXd& x0, double t0_s,
                                       const IntegratorOptions& options)
    : roots_found_(static_cast<std::size_t>(options.root_count), 0), t_(t0_s) {
  const auto n = static_cast<sunindextype>(x0.size());
  if (options.absolute_tolerance.size() != x0.size()) {
    throw std::runtime_error("amtcal::plant SundialsIntegrator: one absolute tolerance per state required");
  }
  impl_ = std::make_unique<Impl>(system, static_cast<int>(x0.size()), options.coloured_jacobian);
  Impl& m = *impl_;
  // SUNDIALS 6.4: the communicator argument is a plain pointer (nullptr = no MPI).
  SUNContext ctx = nullptr;
  check_setup(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  m.ctx.reset(ctx);
  m.y.reset(N_VNew_Serial(n, ctx));
  m.abstol.reset(N_VNew_Serial(n, ctx));
  m.scratch.reset(N_VNew_Serial(n, ctx));
  m.scratch2.reset(N_VNew_Serial(n, ctx));
  if (!m.y || !m.abstol || !m.scratch || !m.scratch2) {
    throw std::runtime_error("amtcal::plant SundialsIntegrator: N_VNew_Serial failed");
  }
  use_eigen_vector_kernels(m.y.get());  // before the integrator clones its work vectors from y
  for (sunindextype i = 0; i < n; ++i) {
    NV_Ith_S(m.y.get(), i) = x0[static_cast<Eigen::Index>(i)];
    NV_Ith_S(m.abstol.get(), i) = options.absolute_tolerance[static_cast<Eigen::Index>(i)];
  }
  m.jac.reset(make_eigen_dense_matrix(n, ctx));
  switch (options.linear_solver) {
    case IntegratorOptions::LinearSolver::BlockTriangularLu:
      m.ls.reset(make_block_lu_solver(ctx, m.n, &m.jacobian.evaluations()));
      break;
    case IntegratorOptions::LinearSolver::SundialsDense:
      m.ls.reset(SUNLinSol_Dense(m.y.get(), m.jac.get(), ctx));
      break;
  }
  if (!m.jac || !m.ls) {
    throw std::runtime_error("amtcal::plant SundialsIntegrator: dense matrix or linear solver allocation failed");
  }
  m.callback_data.system = &system;
  m.callback_data.jacobian = &m.jacobian;
  const BackendSetup setup{ctx,        m.y.get(),        m.abstol.get(),  m.jac.get(),
                           m.ls.get(), &m.callback_data, &m.last_message, t0_s};
  m.backend = options.method == IntegrationMethod::ArkodeDirk ? make_arkode_dirk_backend(setup, options)
                                                              : make_cvode_bdf_backend(setup, options);
  m.callback_data.backend = m.backend.get();
}

SundialsIntegrator::~SundialsIntegrator() = default;

void SundialsIntegrator::reinit(double t0_s, const Eigen::VectorXd& x0) {
  for (int i = 0; i < impl_->n; ++i) NV_Ith_S(impl_->y.get(), i) = x0[i];
  add_counters(accumulated_, impl_->backend->counters());
  impl_->backend->reinit(t0_s, impl_->y.get());
  impl_->jacobian.recheck_structure();  // new mode: check the declared structure again
  t_ = t0_s;
  ++reinits_;
}

IntegratorStep SundialsIntegrator::advance_to(double t_stop_s) {
  IntegratorStep out;
  impl_->last_message.clear();
  IntegratorBackend& backend = *impl_->backend;
  int flag = backend.set_stop_time(t_stop_s);
  if (flag == 0) {
    sunrealtype t_reached = t_;
    flag = backend.evolve(t_stop_s, impl_->y.get(), &t_reached);
    t_ = t_reached;
  }
  out.t_s = t_;
  out.solver_flag = flag;
  if (flag == kBackendRootReturn) {
    out.kind = IntegratorStep::Kind::Root;
    if (!roots_found_.empty()) backend.root_info(roots_found_.data());
  } else if (flag >= 0) {
    out.kind = IntegratorStep::Kind::ReachedStop;
  } else {
    out.kind = IntegratorStep::Kind::Failure;
    out.message = impl_->last_message.empty() ? backend.flag_name(flag) : impl_->last_message;
  }
  return out;
}

Eigen::Map<const Eigen::VectorXd> SundialsIntegrator::state() const {
  return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y.get()), impl_->n);
}

int SundialsIntegrator::largest_error_index() const {
  if (!impl_->backend->local_errors(impl_->scratch.get(), impl_->scratch2.get())) return -1;
  int best = -1;
  double best_value = -1.0;
  for (int i = 0; i < impl_->n; ++i) {
    const double e = NV_Ith_S(impl_->scratch.get(), i) * NV_Ith_S(impl_->scratch2.get(), i);
    const double weighted = std::isfinite(e) ? std::abs(e) : HUGE_VAL;
    if (weighted > best_value) {
      best_value = weighted;
      best = i;
    }
  }
  return best;
}

SolverStats SundialsIntegrator::stats() const {
  SolverStats s = accumulated_;
  add_counters(s, impl_->backend->counters());
  s.rhs_evaluations += impl_->jacobian.rhs_evaluations();  // the solvers count only their own
  s.jacobian_structure_violations = impl_->jacobian.structure_violations();
  s.jacobian_colours = impl_->jacobian.colour_count();
  s.roots_found = roots_;
  s.reinits = reinits_;
  s.last_step_limiting_state = largest_error_index();
  sunrealtype h = 0.0;
  if (impl_->backend->last_step(&h) == 0) s.last_step_size_s = h;
  return s;
}

}  // namespace amtcal::plant
