// The plant's integrator: SUNDIALS CVODE (BDF) or ARKODE ARKStep (ESDIRK) behind one interface,
// Newton with a block-triangular direct linear solver and difference-quotient Jacobians (coloured
// when the model declares its structure), for piecewise-smooth models: the model supplies its
// right-hand side and root functions; the integrator integrates to a stop time, stops at every
// root so the model can switch its mode, re-initializes after such a switch and accumulates
// solver statistics across re-initializations. No SUNDIALS error ever aborts: every failure
// comes back as a flag with the time and the state component with the largest weighted local
// error.
#ifndef AMTCAL_PLANT_SUNDIALS_INTEGRATOR_HPP
#define AMTCAL_PLANT_SUNDIALS_INTEGRATOR_HPP

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "amtcal/plant/ode_system.hpp"

namespace amtcal::plant {

/// Counters accumulated over the integrator's whole life (CVODE and ARKODE reset theirs at re-init).
struct SolverStats {
  long steps = 0;
  long rhs_evaluations = 0;  ///< including those for finite-difference Jacobians
  long jacobian_evaluations = 0;
  long linear_solver_setups = 0;  ///< factorizations of I − gamma J
  long nonlinear_iterations = 0;
  long error_test_failures = 0;
  long convergence_failures = 0;
  long roots_found = 0;  ///< stops at an event (counted by the owner via note_root())
  long reinits = 0;
  /// Dense Jacobians with a nonzero outside the system's declared jacobian_structure(). The
  /// first Jacobian after every (re)initialization is dense and checks; after a violation they
  /// stay dense (and keep checking) until the next re-initialization.
  long jacobian_structure_violations = 0;
  long jacobian_colours = 0;  ///< RHS evaluations per coloured Jacobian (0: always dense)
  /// Diagnostics: the state with the largest weighted local error estimate of the last step
  /// (the one that limits the step size; −1 before the first step).
  int last_step_limiting_state = -1;
  double last_step_size_s = 0.0;  ///< size of the last step taken
};

/// The SUNDIALS integrator behind SundialsIntegrator.
/// CvodeBdf:   CVODE, variable-order BDF (1..max_order).
/// ArkodeDirk: ARKODE ARKStep, a (E)SDIRK method (IntegratorOptions::dirk_table), fully implicit.
///             A one-step method: a step that starts at an input change uses no history from
///             before it, so the zero-order-hold inputs of every 1 ms cost no order ramp-up
///             and no error-test failures on the kink (docs/MODEL.md §7).
enum class IntegrationMethod : int { CvodeBdf, ArkodeDirk };

struct IntegratorOptions {
  IntegrationMethod method = IntegrationMethod::CvodeBdf;
  /// ARKODE DIRK Butcher table (ARKODE_DIRKTableID; ArkodeDirk only). 104 =
  /// ARKODE_ARK324L2SA_DIRK_4_2_3 (ESDIRK, 4 stages, order 3, embedded 2, L-stable, stiffly accurate).
  int dirk_table = 104;
  /// ArkodeDirk: stage predictor (ARKStepSetPredictorMethod; 3 = "cutoff order": the maximum-order
  /// interpolant for stages close to the last step, the first-order one beyond) and Newton
  /// iterations per stage before a convergence failure (ARKODE default 3). Measured on the SiL
  /// shift (docs/MODEL.md §7): 3 / 5 need 35 % fewer RHS evaluations than ARKODE's 0 / 3.
  int dirk_predictor = 3;
  int dirk_max_nonlinear_iterations = 5;
  /// ArkodeDirk: take each stage's f(z_i) from its converged Newton solution instead of a further
  /// RHS evaluation (ARKStepSetDeduceImplicitRhs).
  bool dirk_deduce_implicit_rhs = true;
  double relative_tolerance = 1e-4;    ///< like the thesis's DASSL tolerance (SPEC §3.7)
  Eigen::VectorXd absolute_tolerance;  ///< one per state, in the state's unit
  int root_count = 0;
  long max_steps_per_call = 50000;
  double max_step_s = 0.0;  ///< 0 = unlimited
  /// Direct solver for the Newton systems: BlockTriangularLu (default, a SUNDIALS custom linear
  /// solver, block_triangular_lu.hpp: finds the matrix's block-triangular structure from its
  /// exact zeros and factors only the diagonal blocks with partial pivoting; a matrix without
  /// structure is one dense block), or SUNDIALS's own SUNLinSol_Dense.
  enum class LinearSolver { BlockTriangularLu, SundialsDense };
  LinearSolver linear_solver = LinearSolver::BlockTriangularLu;
  /// CVODE re-factors I − gamma J when gamma changed by more than this fraction (CVODE default 0.3).
  double delta_gamma_max_lsetup = 0.3;
  /// Use the system's jacobian_structure() for coloured difference quotients (checked against
  /// a dense Jacobian after every re-initialization; dense while it does not hold).
  bool coloured_jacobian = true;
  int max_order = 5;                               ///< BDF order limit (CVODE default 5)
  long jacobian_eval_frequency = 51;               ///< max steps between Jacobian evaluations (CVODE default 51)
  long lsetup_frequency = 20;                      ///< max steps between linear-solver setups (CVODE default 20)
  double nonlinear_convergence_coefficient = 0.1;  ///< Newton convergence test coefficient (CVODE default 0.1)
};

/// Result of one advance_to() call.
struct IntegratorStep {
  enum class Kind { ReachedStop, Root, Failure };
  Kind kind = Kind::ReachedStop;
  double t_s = 0.0;     ///< time reached
  int solver_flag = 0;  ///< CVODE / ARKODE return flag (success, root return, stop-time return or negative)
  std::string message;  ///< the solver's own message for a failure
};

class IntegratorBackend;  // CVODE BDF or ARKODE ESDIRK (src/integrator_backend.hpp)

class SundialsIntegrator {
 public:
  /// Throws std::runtime_error when SUNDIALS cannot allocate or set itself up (a programming
  /// or resource error, not a simulation failure).
  SundialsIntegrator(OdeSystem& system, const Eigen::VectorXd& x0, double t0_s, const IntegratorOptions& options);
  ~SundialsIntegrator();
  SundialsIntegrator(const SundialsIntegrator&) = delete;
  SundialsIntegrator& operator=(const SundialsIntegrator&) = delete;

  /// Restart the integration from (t0, x0): after a mode switch, an input change or a restore.
  void reinit(double t0_s, const Eigen::VectorXd& x0);
  /// Integrate until t_stop_s (never beyond it) or the first root, whichever comes first.
  IntegratorStep advance_to(double t_stop_s);
  /// After an IntegratorStep::Kind::Root: which root functions changed sign (+1 rising, -1 falling, 0 none).
  const std::vector<int>& roots_found() const { return roots_found_; }
  /// The solution at the last time reached.
  Eigen::Map<const Eigen::VectorXd> state() const;
  double time_s() const { return t_; }
  /// Index of the state with the largest weighted local error estimate of the last step
  /// (after a failure: the component that made the solver give up).
  int largest_error_index() const;
  SolverStats stats() const;
  void note_root() { ++roots_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<int> roots_found_;
  double t_ = 0.0;
  long roots_ = 0;
  long reinits_ = 0;
  SolverStats accumulated_{};  ///< counters of solver runs before the last re-init
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SUNDIALS_INTEGRATOR_HPP
