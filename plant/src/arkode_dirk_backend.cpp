// ARKODE ARKStep with a fully implicit (E)SDIRK table, as an IntegratorBackend.
#include <arkode/arkode_arkstep.h>

#include <cstdlib>
#include <stdexcept>

#include "integrator_backend.hpp"
#include "sundials_callbacks.hpp"
#include "sundials_support.hpp"

namespace amtcal::plant {

namespace {

static_assert(ARK_ROOT_RETURN == kBackendRootReturn);

class ArkodeDirkBackend final : public IntegratorBackend {
 public:
  ArkodeDirkBackend(const BackendSetup& setup, const IntegratorOptions& options) {
    mem_ = ARKStepCreate(nullptr, rhs_callback, setup.t0_s, setup.y, setup.ctx);  // fully implicit
    if (mem_ == nullptr) throw std::runtime_error("amtcal::plant SundialsIntegrator: ARKStepCreate failed");
    // The destructor does not run for a constructor that throws.
    try {
      check_setup(ARKStepSetErrHandlerFn(mem_, error_handler_callback, setup.last_message), "ARKStepSetErrHandlerFn");
      check_setup(ARKStepSetUserData(mem_, setup.user_data), "ARKStepSetUserData");
      check_setup(ARKStepSVtolerances(mem_, options.relative_tolerance, setup.abstol), "ARKStepSVtolerances");
      check_setup(ARKStepSetLinearSolver(mem_, setup.linear_solver, setup.jacobian), "ARKStepSetLinearSolver");
      check_setup(ARKStepSetJacFn(mem_, jacobian_callback), "ARKStepSetJacFn");
      check_setup(ARKStepSetTableNum(mem_, static_cast<ARKODE_DIRKTableID>(options.dirk_table), ARKODE_ERK_NONE),
                  "ARKStepSetTableNum");
      check_setup(ARKStepSetMaxNumSteps(mem_, options.max_steps_per_call), "ARKStepSetMaxNumSteps");
      check_setup(ARKStepSetPredictorMethod(mem_, options.dirk_predictor), "ARKStepSetPredictorMethod");
      check_setup(ARKStepSetMaxNonlinIters(mem_, options.dirk_max_nonlinear_iterations), "ARKStepSetMaxNonlinIters");
      check_setup(ARKStepSetDeduceImplicitRhs(mem_, options.dirk_deduce_implicit_rhs ? SUNTRUE : SUNFALSE),
                  "ARKStepSetDeduceImplicitRhs");
      if (options.max_step_s > 0.0) check_setup(ARKStepSetMaxStep(mem_, options.max_step_s), "ARKStepSetMaxStep");
      if (options.root_count > 0) {
        check_setup(ARKStepRootInit(mem_, options.root_count, root_callback), "ARKStepRootInit");
        // Root functions of inactive modes are held constant on purpose.
        check_setup(ARKStepSetNoInactiveRootWarn(mem_), "ARKStepSetNoInactiveRootWarn");
      }
    } catch (...) {
      ARKStepFree(&mem_);
      throw;
    }
  }
  ~ArkodeDirkBackend() override {
    if (mem_ != nullptr) ARKStepFree(&mem_);
  }
  ArkodeDirkBackend(const ArkodeDirkBackend&) = delete;
  ArkodeDirkBackend& operator=(const ArkodeDirkBackend&) = delete;

  // A full re-initialization, like CVODE's (new first-step estimate, new Jacobian, counters
  // restart): ARKStepReset would keep the Jacobian, step-size and convergence-rate history, so a
  // run from a restored snapshot would depend on what the integrator did before it (not
  // bit-identical).
  void reinit(double t0_s, N_Vector y) override {
    check_setup(ARKStepReInit(mem_, nullptr, rhs_callback, t0_s, y), "ARKStepReInit");
  }
  int set_stop_time(double t_stop_s) override { return ARKStepSetStopTime(mem_, t_stop_s); }
  int evolve(double t_out_s, N_Vector y, double* t_reached_s) override {
    return ARKStepEvolve(mem_, t_out_s, y, t_reached_s, ARK_NORMAL);
  }
  void root_info(int* directions) override { ARKStepGetRootInfo(mem_, directions); }
  std::string flag_name(int flag) const override {
    char* name = ARKStepGetReturnFlagName(flag);  // malloc'ed
    std::string out = name != nullptr ? std::string(name) : std::string();
    std::free(name);
    return out;
  }
  int current_step(double* h_s) override { return ARKStepGetCurrentStep(mem_, h_s); }
  int error_weights(N_Vector w) override { return ARKStepGetErrWeights(mem_, w); }
  bool local_errors(N_Vector weights, N_Vector errors) override {
    return ARKStepGetErrWeights(mem_, weights) == ARK_SUCCESS && ARKStepGetEstLocalErrors(mem_, errors) == ARK_SUCCESS;
  }
  int last_step(double* h_s) override { return ARKStepGetLastStep(mem_, h_s); }
  SolverStats counters() override {
    SolverStats s;
    long v = 0, explicit_rhs = 0;
    if (ARKStepGetNumSteps(mem_, &v) == ARK_SUCCESS) s.steps = v;
    if (ARKStepGetNumRhsEvals(mem_, &explicit_rhs, &v) == ARK_SUCCESS) s.rhs_evaluations = v;
    if (ARKStepGetNumLinRhsEvals(mem_, &v) == ARK_SUCCESS) s.rhs_evaluations += v;
    if (ARKStepGetNumJacEvals(mem_, &v) == ARK_SUCCESS) s.jacobian_evaluations = v;
    if (ARKStepGetNumLinSolvSetups(mem_, &v) == ARK_SUCCESS) s.linear_solver_setups = v;
    if (ARKStepGetNumNonlinSolvIters(mem_, &v) == ARK_SUCCESS) s.nonlinear_iterations = v;
    if (ARKStepGetNumErrTestFails(mem_, &v) == ARK_SUCCESS) s.error_test_failures = v;
    if (ARKStepGetNumNonlinSolvConvFails(mem_, &v) == ARK_SUCCESS) s.convergence_failures = v;
    return s;
  }

 private:
  void* mem_ = nullptr;
};

}  // namespace

std::unique_ptr<IntegratorBackend> make_arkode_dirk_backend(const BackendSetup& setup,
                                                            const IntegratorOptions& options) {
  return std::make_unique<ArkodeDirkBackend>(setup, options);
}

}  // namespace amtcal::plant
