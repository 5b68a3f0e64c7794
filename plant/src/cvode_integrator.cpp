#include "amtcal/plant/cvode_integrator.hpp"

#include "amtcal/plant/block_triangular_lu.hpp"

#include <arkode/arkode_arkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

namespace amtcal::plant {

namespace {

// CVODE's user data: the model, and what the Jacobian tells the linear solver.
struct Callbacks {
  OdeSystem* system = nullptr;
  void* mem = nullptr;
  // The integrator's current step and error weights (CVODE's or ARKStep's getter: same signatures).
  int (*get_current_step)(void*, sunrealtype*) = CVodeGetCurrentStep;
  int (*get_error_weights)(void*, N_Vector) = CVodeGetErrWeights;
  long jacobian_evaluations = 0;  ///< the linear solver re-plans its blocks only after a new Jacobian
  long jacobian_rhs_evaluations = 0;
  std::vector<double> work, increment;
  // Declared structure (OdeSystem::jacobian_structure) and its column colouring; the first
  // Jacobian after every (re)initialization is dense and checks the structure.
  std::vector<unsigned char> structure;
  std::vector<std::vector<int>> colours;
  bool structure_checked = false;
  bool structure_holds = false;
  long structure_violations = 0;
};

// Greedy colouring in column order (Curtis-Powell-Reid): a column joins the first group none of
// whose columns has a possible nonzero in one of its rows.
std::vector<std::vector<int>> colour_columns(const std::vector<unsigned char>& structure, std::size_t n) {
  std::vector<std::vector<int>> groups;
  std::vector<std::vector<unsigned char>> rows_used;
  for (std::size_t j = 0; j < n; ++j) {
    const unsigned char* nz = structure.data() + j * n;
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
      bool clash = false;
      for (std::size_t i = 0; i < n && !clash; ++i) clash = nz[i] != 0 && rows_used[g][i] != 0;
      if (!clash) break;
    }
    if (g == groups.size()) {
      groups.emplace_back();
      rows_used.emplace_back(n, 0);
    }
    groups[g].push_back(static_cast<int>(j));
    for (std::size_t i = 0; i < n; ++i) rows_used[g][i] = static_cast<unsigned char>(rows_used[g][i] | nz[i]);
  }
  return groups;
}

int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  return static_cast<Callbacks*>(user_data)->system->rhs(t, NV_DATA_S(y), NV_DATA_S(ydot));
}

int root_trampoline(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
  static_cast<Callbacks*>(user_data)->system->roots(t, NV_DATA_S(y), gout);
  return 0;
}

// Difference-quotient Jacobian with CVODE's own increments (cvLsDenseDQJac):
// inc_j = max(sqrt(uround) |y_j|, min_inc / ewt_j), min_inc = 1000 |h| uround n ||f||_wrms.
// Dense (one RHS per column) for the first Jacobian after every (re)initialization, which also
// checks that every nonzero lies inside the system's declared structure; while it does, the
// following Jacobians perturb one colour of structurally independent columns per RHS call.
// Written here also so that the linear solver learns when the Jacobian (and so possibly its
// pattern of zeros) is new; CVODE re-uses one Jacobian for about ten linear-solver setups.
int dense_dq(Callbacks* cb, sunrealtype t, double* yv, const double* f0, double* data, std::size_t n) {
  double* f1 = cb->work.data();
  for (std::size_t j = 0; j < n; ++j) {
    const double y_j = yv[j];
    yv[j] = y_j + cb->increment[j];
    ++cb->jacobian_rhs_evaluations;
    const int flag = cb->system->rhs(t, yv, f1);
    yv[j] = y_j;
    if (flag != 0) return flag;
    const double inv = 1.0 / cb->increment[j];
    double* col = data + j * n;
    for (std::size_t i = 0; i < n; ++i) col[i] = (f1[i] - f0[i]) * inv;
  }
  if (!cb->structure.empty()) {
    bool holds = true;
    for (std::size_t k = 0; k < n * n && holds; ++k) holds = data[k] == 0.0 || cb->structure[k] != 0;
    cb->structure_holds = holds;
    if (!holds) ++cb->structure_violations;
    cb->structure_checked = true;
  }
  return 0;
}

int coloured_dq(Callbacks* cb, sunrealtype t, double* yv, const double* f0, double* data, std::size_t n) {
  double* f1 = cb->work.data();
  std::fill(data, data + n * n, 0.0);
  for (const std::vector<int>& group : cb->colours) {
    for (int j : group) yv[j] += cb->increment[static_cast<std::size_t>(j)];
    ++cb->jacobian_rhs_evaluations;
    const int flag = cb->system->rhs(t, yv, f1);
    // Restore exactly (y + inc − inc need not round back to y).
    for (int j : group) yv[j] = cb->work[n + static_cast<std::size_t>(j)];
    if (flag != 0) return flag;
    for (int j : group) {
      const auto js = static_cast<std::size_t>(j);
      const unsigned char* nz = cb->structure.data() + js * n;
      double* col = data + js * n;
      const double inv = 1.0 / cb->increment[js];
      for (std::size_t i = 0; i < n; ++i) {
        if (nz[i] != 0) col[i] = (f1[i] - f0[i]) * inv;
      }
    }
  }
  return 0;
}

int jacobian_trampoline(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data, N_Vector tmp1, N_Vector,
                        N_Vector) {
  auto* cb = static_cast<Callbacks*>(user_data);
  sunrealtype h = 0.0;
  if (cb->get_current_step(cb->mem, &h) != 0) return -1;
  if (cb->get_error_weights(cb->mem, tmp1) != 0) return -1;
  ++cb->jacobian_evaluations;
  const auto n = static_cast<std::size_t>(NV_LENGTH_S(y));
  const double* ewt = NV_DATA_S(tmp1);
  double* yv = NV_DATA_S(y);  // perturbed in place and restored, as CVODE does
  const double uround = SUN_UNIT_ROUNDOFF;
  const double fnorm = N_VWrmsNorm(fy, tmp1);
  const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * static_cast<double>(n) * fnorm : 1.0;
  for (std::size_t j = 0; j < n; ++j) {
    cb->increment[j] = std::max(std::sqrt(uround) * std::abs(yv[j]), min_inc / ewt[j]);
    cb->work[n + j] = yv[j];
  }
  const bool coloured = !cb->colours.empty() && cb->structure_checked && cb->structure_holds;
  return coloured ? coloured_dq(cb, t, yv, NV_DATA_S(fy), SUNDenseMatrix_Data(jac), n)
                  : dense_dq(cb, t, yv, NV_DATA_S(fy), SUNDenseMatrix_Data(jac), n);
}

void check(int flag, const char* what) {
  if (flag < 0) {
    throw std::runtime_error(std::string("amtcal::plant CVODE setup failed in ") + what + " (flag " +
                             std::to_string(flag) + ")");
  }
}

// The dense SUNMatrix of SUNDIALS with two of its kernels replaced by Eigen's vectorized ones:
// copy (CVODE saves / restores the Jacobian at every linear-solver setup) and "scale and add
// identity" (forms I − gamma J). callgrind: the SUNDIALS versions cost ~25 k instructions each
// for a 28×28 matrix, 19 % of the plant's run time. The matrix stays a SUNMATRIX_DENSE with the
// same column-major storage, so CVODE's difference-quotient Jacobian still works on it.
int dense_copy_eigen(SUNMatrix a, SUNMatrix b) {
  const auto rows = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(a));
  const auto cols = static_cast<Eigen::Index>(SUNDenseMatrix_Columns(a));
  if (SUNDenseMatrix_Rows(b) != rows || SUNDenseMatrix_Columns(b) != cols) return SUNMAT_ILL_INPUT;
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(b), rows, cols) =
      Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(a), rows, cols);
  return SUNMAT_SUCCESS;
}

int dense_zero_eigen(SUNMatrix a) {
  Eigen::Map<Eigen::ArrayXd>(SUNDenseMatrix_Data(a), static_cast<Eigen::Index>(SUNDenseMatrix_LData(a))).setZero();
  return SUNMAT_SUCCESS;
}

int dense_scale_add_identity_eigen(sunrealtype c, SUNMatrix a) {
  const auto rows = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(a));
  const auto cols = static_cast<Eigen::Index>(SUNDenseMatrix_Columns(a));
  Eigen::Map<Eigen::MatrixXd> m(SUNDenseMatrix_Data(a), rows, cols);
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}

// The block-triangular LU (block_triangular_lu.hpp) as a SUNDIALS custom linear solver. It
// looks for a new pattern of zeros only after a new Jacobian: I − gamma J of a re-used
// Jacobian has the same zeros.
struct BlockLuContent {
  explicit BlockLuContent(int n) : lu(n) {}
  BlockTriangularLu lu;
  const Callbacks* callbacks = nullptr;
  long planned_for_jacobian = -1;
};

BlockLuContent* block_lu(SUNLinearSolver s) { return static_cast<BlockLuContent*>(s->content); }

SUNLinearSolver make_block_lu_solver(SUNContext ctx, int n, const Callbacks* callbacks) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (s == nullptr) return nullptr;
  auto* content = new BlockLuContent(n);  // owned by the solver, deleted in its free op
  content->callbacks = callbacks;
  s->content = content;
  s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  s->ops->initialize = [](SUNLinearSolver) { return SUNLS_SUCCESS; };
  s->ops->setup = [](SUNLinearSolver solver, SUNMatrix m) {
    // Singular block: recoverable, CVODE retries with a smaller step.
    BlockLuContent* c = block_lu(solver);
    const bool new_jacobian = c->planned_for_jacobian != c->callbacks->jacobian_evaluations;
    c->planned_for_jacobian = c->callbacks->jacobian_evaluations;
    const bool ok = new_jacobian ? c->lu.factor(SUNDenseMatrix_Data(m)) : c->lu.refactor(SUNDenseMatrix_Data(m));
    return ok ? SUNLS_SUCCESS : static_cast<int>(SUNLS_LUFACT_FAIL);
  };
  s->ops->solve = [](SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
    double* v = N_VGetArrayPointer(x);
    const double* rhs = N_VGetArrayPointer(b);
    if (v != rhs) std::copy(rhs, rhs + N_VGetLength(b), v);
    block_lu(solver)->lu.solve(v);
    return SUNLS_SUCCESS;
  };
  s->ops->free = [](SUNLinearSolver solver) {
    if (solver == nullptr) return SUNLS_SUCCESS;
    delete block_lu(solver);
    solver->content = nullptr;
    SUNLinSolFreeEmpty(solver);
    return SUNLS_SUCCESS;
  };
  return s;
}

SUNMatrix make_dense_matrix(sunindextype n, SUNContext ctx);

// Vector kernels CVODE calls most (callgrind: N_VLinearSum_Serial and N_VWSqrSumLocal_Serial,
// 18 % of the run), replaced by Eigen's vectorized expressions on the same serial storage.
// CVODE clones all its work vectors from the state vector and clones copy the ops table.
// NV_DATA_S / NV_LENGTH_S read the serial vector's fields directly: N_VGetArrayPointer and
// N_VGetLength are two indirect calls each, a third of these kernels' cost at n = 28.
Eigen::Map<Eigen::ArrayXd> as_array(N_Vector v) {
  return Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(v), static_cast<Eigen::Index>(NV_LENGTH_S(v)));
}

void linear_sum_eigen(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  as_array(z) = a * as_array(x) + b * as_array(y);  // coefficient-wise: z may alias x or y
}

void scale_eigen(sunrealtype c, N_Vector x, N_Vector z) { as_array(z) = c * as_array(x); }

// z = sum c_i X_i (ARKODE's stage right-hand sides and solution updates), one pass per term
// instead of SUNDIALS's fallback chain of scale and linear sums. SUNDIALS allows z to be X[0]
// only (its own fallback overwrites z first), which the first term handles.
int linear_combination_eigen(int nvec, sunrealtype* c, N_Vector* x, N_Vector z) {
  if (nvec < 1) return -1;
  auto out = as_array(z);
  out = c[0] * as_array(x[0]);
  for (int i = 1; i < nvec; ++i) out += c[i] * as_array(x[i]);
  return 0;
}

sunrealtype wsqrsum_eigen(N_Vector x, N_Vector w) { return (as_array(x) * as_array(w)).square().sum(); }

sunrealtype wrmsnorm_eigen(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum_eigen(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}

// The element-wise kernels of CVODE's error weights (every step) and Newton updates.
void const_eigen(sunrealtype c, N_Vector z) { as_array(z).setConstant(c); }
void abs_eigen(N_Vector x, N_Vector z) { as_array(z) = as_array(x).abs(); }
void inv_eigen(N_Vector x, N_Vector z) { as_array(z) = as_array(x).inverse(); }
void add_const_eigen(N_Vector x, sunrealtype b, N_Vector z) { as_array(z) = as_array(x) + b; }
void prod_eigen(N_Vector x, N_Vector y, N_Vector z) { as_array(z) = as_array(x) * as_array(y); }

void use_eigen_vector_kernels(N_Vector v) {
  v->ops->nvlinearcombination = linear_combination_eigen;
  v->ops->nvconst = const_eigen;
  v->ops->nvabs = abs_eigen;
  v->ops->nvinv = inv_eigen;
  v->ops->nvaddconst = add_const_eigen;
  v->ops->nvprod = prod_eigen;
  v->ops->nvlinearsum = linear_sum_eigen;
  v->ops->nvscale = scale_eigen;
  v->ops->nvwsqrsumlocal = wsqrsum_eigen;
  v->ops->nvwrmsnorm = wrmsnorm_eigen;
}

SUNMatrix clone_dense_eigen(SUNMatrix a) { return make_dense_matrix(SUNDenseMatrix_Rows(a), a->sunctx); }

SUNMatrix make_dense_matrix(sunindextype n, SUNContext ctx) {
  SUNMatrix m = SUNDenseMatrix(n, n, ctx);
  if (m == nullptr) return nullptr;
  m->ops->copy = dense_copy_eigen;
  m->ops->scaleaddi = dense_scale_add_identity_eigen;
  m->ops->zero = dense_zero_eigen;
  m->ops->clone = clone_dense_eigen;  // CVODE's saved Jacobian gets the same kernels
  return m;
}

}  // namespace

// Every SUNDIALS object is owned here and destroyed in reverse order of creation.
struct CvodeIntegrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  N_Vector scratch = nullptr;
  N_Vector scratch2 = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  bool ark = false;  ///< mem is an ARKStep memory (IntegrationMethod::ArkodeDirk), else CVODE's
  Callbacks callbacks;
  std::string last_message;
  int n = 0;

  ~Impl() {
    if (mem != nullptr) {
      if (ark) {
        ARKStepFree(&mem);
      } else {
        CVodeFree(&mem);
      }
    }
    if (ls != nullptr) SUNLinSolFree(ls);
    if (jac != nullptr) SUNMatDestroy(jac);
    if (scratch2 != nullptr) N_VDestroy(scratch2);
    if (scratch != nullptr) N_VDestroy(scratch);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
};
namespace {
// CVODE and ARKODE report errors through this handler instead of printing to stderr; the text
// is kept and returned with the failure.
void error_handler(int error_code, const char* module, const char* function, char* msg, void* eh_data) {
  auto* message = static_cast<std::string*>(eh_data);
  *message = std::string(module) + "::" + function + " (" + std::to_string(error_code) + "): " + msg;
}

// The counters of the current CVODE run (CVODE resets them at every re-initialization).
SolverStats cvode_counters(void* mem) {
  SolverStats s;
  long v = 0;
  if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS) s.steps = v;
  if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS) s.rhs_evaluations = v;
  if (CVodeGetNumLinRhsEvals(mem, &v) == CV_SUCCESS) s.rhs_evaluations += v;
  if (CVodeGetNumJacEvals(mem, &v) == CV_SUCCESS) s.jacobian_evaluations = v;
  if (CVodeGetNumLinSolvSetups(mem, &v) == CV_SUCCESS) s.linear_solver_setups = v;
  if (CVodeGetNumNonlinSolvIters(mem, &v) == CV_SUCCESS) s.nonlinear_iterations = v;
  if (CVodeGetNumErrTestFails(mem, &v) == CV_SUCCESS) s.error_test_failures = v;
  if (CVodeGetNumNonlinSolvConvFails(mem, &v) == CV_SUCCESS) s.convergence_failures = v;
  return s;
}

// The counters of the current ARKStep run (ARKStepReInit resets them).
SolverStats arkstep_counters(void* mem) {
  SolverStats s;
  long v = 0, explicit_rhs = 0;
  if (ARKStepGetNumSteps(mem, &v) == ARK_SUCCESS) s.steps = v;
  if (ARKStepGetNumRhsEvals(mem, &explicit_rhs, &v) == ARK_SUCCESS) s.rhs_evaluations = v;
  if (ARKStepGetNumLinRhsEvals(mem, &v) == ARK_SUCCESS) s.rhs_evaluations += v;
  if (ARKStepGetNumJacEvals(mem, &v) == ARK_SUCCESS) s.jacobian_evaluations = v;
  if (ARKStepGetNumLinSolvSetups(mem, &v) == ARK_SUCCESS) s.linear_solver_setups = v;
  if (ARKStepGetNumNonlinSolvIters(mem, &v) == ARK_SUCCESS) s.nonlinear_iterations = v;
  if (ARKStepGetNumErrTestFails(mem, &v) == ARK_SUCCESS) s.error_test_failures = v;
  if (ARKStepGetNumNonlinSolvConvFails(mem, &v) == ARK_SUCCESS) s.convergence_failures = v;
  return s;
}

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

void CvodeIntegrator::setup_cvode(const IntegratorOptions& options, double t0_s) {
  Impl& m = *impl_;
  m.mem = CVodeCreate(CV_BDF, m.ctx);
  if (m.mem == nullptr) throw std::runtime_error("amtcal::plant CvodeIntegrator: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(m.mem, error_handler, &m.last_message), "CVodeSetErrHandlerFn");
  check(CVodeInit(m.mem, rhs_trampoline, t0_s, m.y), "CVodeInit");
  check(CVodeSetUserData(m.mem, &m.callbacks), "CVodeSetUserData");
  check(CVodeSVtolerances(m.mem, options.relative_tolerance, m.abstol), "CVodeSVtolerances");
  check(CVodeSetLinearSolver(m.mem, m.ls, m.jac), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(m.mem, jacobian_trampoline), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(m.mem, options.max_steps_per_call), "CVodeSetMaxNumSteps");
  check(CVodeSetDeltaGammaMaxLSetup(m.mem, options.delta_gamma_max_lsetup), "CVodeSetDeltaGammaMaxLSetup");
  check(CVodeSetMaxOrd(m.mem, options.max_order), "CVodeSetMaxOrd");
  check(CVodeSetJacEvalFrequency(m.mem, options.jacobian_eval_frequency), "CVodeSetJacEvalFrequency");
  check(CVodeSetLSetupFrequency(m.mem, options.lsetup_frequency), "CVodeSetLSetupFrequency");
  check(CVodeSetNonlinConvCoef(m.mem, options.nonlinear_convergence_coefficient), "CVodeSetNonlinConvCoef");
  if (options.max_step_s > 0.0) check(CVodeSetMaxStep(m.mem, options.max_step_s), "CVodeSetMaxStep");
  if (options.root_count > 0) {
    check(CVodeRootInit(m.mem, options.root_count, root_trampoline), "CVodeRootInit");
    // Root functions of inactive modes are held constant on purpose.
    check(CVodeSetNoInactiveRootWarn(m.mem), "CVodeSetNoInactiveRootWarn");
  }
}

void CvodeIntegrator::setup_arkstep(const IntegratorOptions& options, double t0_s) {
  Impl& m = *impl_;
  m.ark = true;
  m.callbacks.get_current_step = ARKStepGetCurrentStep;
  m.callbacks.get_error_weights = ARKStepGetErrWeights;
  m.mem = ARKStepCreate(nullptr, rhs_trampoline, t0_s, m.y, m.ctx);  // fully implicit
  if (m.mem == nullptr) throw std::runtime_error("amtcal::plant CvodeIntegrator: ARKStepCreate failed");
  check(ARKStepSetErrHandlerFn(m.mem, error_handler, &m.last_message), "ARKStepSetErrHandlerFn");
  check(ARKStepSetUserData(m.mem, &m.callbacks), "ARKStepSetUserData");
  check(ARKStepSVtolerances(m.mem, options.relative_tolerance, m.abstol), "ARKStepSVtolerances");
  check(ARKStepSetLinearSolver(m.mem, m.ls, m.jac), "ARKStepSetLinearSolver");
  check(ARKStepSetJacFn(m.mem, jacobian_trampoline), "ARKStepSetJacFn");
  check(ARKStepSetTableNum(m.mem, static_cast<ARKODE_DIRKTableID>(options.dirk_table), ARKODE_ERK_NONE),
        "ARKStepSetTableNum");
  check(ARKStepSetMaxNumSteps(m.mem, options.max_steps_per_call), "ARKStepSetMaxNumSteps");
  check(ARKStepSetPredictorMethod(m.mem, options.dirk_predictor), "ARKStepSetPredictorMethod");
  check(ARKStepSetMaxNonlinIters(m.mem, options.dirk_max_nonlinear_iterations), "ARKStepSetMaxNonlinIters");
  check(ARKStepSetDeduceImplicitRhs(m.mem, options.dirk_deduce_implicit_rhs ? SUNTRUE : SUNFALSE),
        "ARKStepSetDeduceImplicitRhs");
  if (options.max_step_s > 0.0) check(ARKStepSetMaxStep(m.mem, options.max_step_s), "ARKStepSetMaxStep");
  if (options.root_count > 0) {
    check(ARKStepRootInit(m.mem, options.root_count, root_trampoline), "ARKStepRootInit");
    check(ARKStepSetNoInactiveRootWarn(m.mem), "ARKStepSetNoInactiveRootWarn");
  }
}

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const Eigen::VectorXd& x0, double t0_s,
                                 const IntegratorOptions& options)
    : impl_(std::make_unique<Impl>()), roots_found_(static_cast<std::size_t>(options.root_count), 0), t_(t0_s) {
  const auto n = static_cast<sunindextype>(x0.size());
  impl_->n = static_cast<int>(x0.size());
  if (options.absolute_tolerance.size() != x0.size()) {
    throw std::runtime_error("amtcal::plant CvodeIntegrator: one absolute tolerance per state required");
  }
  // SUNDIALS 6.4: the communicator argument is a plain pointer (nullptr = no MPI).
  check(SUNContext_Create(nullptr, &impl_->ctx), "SUNContext_Create");
  impl_->y = N_VNew_Serial(n, impl_->ctx);
  impl_->abstol = N_VNew_Serial(n, impl_->ctx);
  impl_->scratch = N_VNew_Serial(n, impl_->ctx);
  impl_->scratch2 = N_VNew_Serial(n, impl_->ctx);
  if (impl_->y == nullptr || impl_->abstol == nullptr || impl_->scratch == nullptr || impl_->scratch2 == nullptr) {
    throw std::runtime_error("amtcal::plant CvodeIntegrator: N_VNew_Serial failed");
  }
  use_eigen_vector_kernels(impl_->y);  // before the integrator clones its work vectors from y
  for (sunindextype i = 0; i < n; ++i) {
    NV_Ith_S(impl_->y, i) = x0[static_cast<Eigen::Index>(i)];
    NV_Ith_S(impl_->abstol, i) = options.absolute_tolerance[static_cast<Eigen::Index>(i)];
  }
  impl_->callbacks.system = &system;
  impl_->callbacks.work.resize(2 * static_cast<std::size_t>(impl_->n));  // f(y + inc), saved y
  impl_->callbacks.increment.resize(static_cast<std::size_t>(impl_->n));
  if (options.coloured_jacobian) {
    impl_->callbacks.structure = system.jacobian_structure();
    const auto nn = static_cast<std::size_t>(impl_->n) * static_cast<std::size_t>(impl_->n);
    if (impl_->callbacks.structure.size() == nn) {
      impl_->callbacks.colours = colour_columns(impl_->callbacks.structure, static_cast<std::size_t>(impl_->n));
    } else {
      impl_->callbacks.structure.clear();  // unknown: always dense
    }
  }
  impl_->jac = make_dense_matrix(n, impl_->ctx);
  switch (options.linear_solver) {
    case IntegratorOptions::LinearSolver::BlockTriangularLu:
      impl_->ls = make_block_lu_solver(impl_->ctx, impl_->n, &impl_->callbacks);
      break;
    case IntegratorOptions::LinearSolver::SundialsDense:
      impl_->ls = SUNLinSol_Dense(impl_->y, impl_->jac, impl_->ctx);
      break;
  }
  if (impl_->jac == nullptr || impl_->ls == nullptr) {
    throw std::runtime_error("amtcal::plant CvodeIntegrator: dense matrix or linear solver allocation failed");
  }
  if (options.method == IntegrationMethod::ArkodeDirk) {
    setup_arkstep(options, t0_s);
  } else {
    setup_cvode(options, t0_s);
  }
  impl_->callbacks.mem = impl_->mem;
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reinit(double t0_s, const Eigen::VectorXd& x0) {
  for (int i = 0; i < impl_->n; ++i) NV_Ith_S(impl_->y, i) = x0[i];
  if (impl_->ark) {
    // A full re-initialization, like CVODE's (new first-step estimate, new Jacobian, counters
    // restart): ARKStepReset would keep the Jacobian, step-size and convergence-rate history,
    // so a run from a restored snapshot would depend on what the integrator did before it (not
    // bit-identical).
    add_counters(accumulated_, arkstep_counters(impl_->mem));
    check(ARKStepReInit(impl_->mem, nullptr, rhs_trampoline, t0_s, impl_->y), "ARKStepReInit");
  } else {
    add_counters(accumulated_, cvode_counters(impl_->mem));
    check(CVodeReInit(impl_->mem, t0_s, impl_->y), "CVodeReInit");
  }
  impl_->callbacks.structure_checked = false;  // new mode: check the declared structure again
  t_ = t0_s;
  ++reinits_;
}

IntegratorStep CvodeIntegrator::advance_to(double t_stop_s) {
  IntegratorStep out;
  impl_->last_message.clear();
  void* mem = impl_->mem;
  int flag = impl_->ark ? ARKStepSetStopTime(mem, t_stop_s) : CVodeSetStopTime(mem, t_stop_s);
  if (flag == 0) {
    sunrealtype t_reached = t_;
    flag = impl_->ark ? ARKStepEvolve(mem, t_stop_s, impl_->y, &t_reached, ARK_NORMAL)
                      : CVode(mem, t_stop_s, impl_->y, &t_reached, CV_NORMAL);
    t_ = t_reached;
  }
  out.t_s = t_;
  out.cvode_flag = flag;
  // CV_ROOT_RETURN == ARK_ROOT_RETURN, CV_TSTOP_RETURN == ARK_TSTOP_RETURN, failures < 0.
  if (flag == CV_ROOT_RETURN) {
    out.kind = IntegratorStep::Kind::Root;
    if (!roots_found_.empty()) {
      if (impl_->ark) {
        ARKStepGetRootInfo(mem, roots_found_.data());
      } else {
        CVodeGetRootInfo(mem, roots_found_.data());
      }
    }
  } else if (flag >= 0) {
    out.kind = IntegratorStep::Kind::ReachedStop;
  } else {
    out.kind = IntegratorStep::Kind::Failure;
    // Both return a malloc'ed name.
    char* name = impl_->ark ? ARKStepGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag);
    out.message = impl_->last_message.empty() && name != nullptr ? std::string(name) : impl_->last_message;
    std::free(name);
  }
  return out;
}

Eigen::Map<const Eigen::VectorXd> CvodeIntegrator::state() const {
  return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n);
}

int CvodeIntegrator::largest_error_index() const {
  const bool ok = impl_->ark ? ARKStepGetErrWeights(impl_->mem, impl_->scratch) == ARK_SUCCESS &&
                                   ARKStepGetEstLocalErrors(impl_->mem, impl_->scratch2) == ARK_SUCCESS
                             : CVodeGetErrWeights(impl_->mem, impl_->scratch) == CV_SUCCESS &&
                                   CVodeGetEstLocalErrors(impl_->mem, impl_->scratch2) == CV_SUCCESS;
  if (!ok) return -1;
  int best = -1;
  double best_value = -1.0;
  for (int i = 0; i < impl_->n; ++i) {
    const double e = NV_Ith_S(impl_->scratch, i) * NV_Ith_S(impl_->scratch2, i);
    const double weighted = std::isfinite(e) ? std::abs(e) : HUGE_VAL;
    if (weighted > best_value) {
      best_value = weighted;
      best = i;
    }
  }
  return best;
}

SolverStats CvodeIntegrator::stats() const {
  SolverStats s = accumulated_;
  add_counters(s, impl_->ark ? arkstep_counters(impl_->mem) : cvode_counters(impl_->mem));
  s.rhs_evaluations += impl_->callbacks.jacobian_rhs_evaluations;  // the integrators count only their own
  s.jacobian_structure_violations = impl_->callbacks.structure_violations;
  s.jacobian_colours = static_cast<long>(impl_->callbacks.colours.size());
  s.roots_found = roots_;
  s.reinits = reinits_;
  s.last_step_limiting_state = largest_error_index();
  sunrealtype h = 0.0;
  const int flag = impl_->ark ? ARKStepGetLastStep(impl_->mem, &h) : CVodeGetLastStep(impl_->mem, &h);
  if (flag == 0) s.last_step_size_s = h;
  return s;
}

}  // namespace amtcal::plant
