// CVODE, variable-order BDF with Newton iterations, as an IntegratorBackend.
#include <cvode/cvode.h>

#include <cstdlib>
#include <stdexcept>

#include "integrator_backend.hpp"
#include "sundials_callbacks.hpp"
#include "sundials_support.hpp"

namespace amtcal::plant {

namespace {

static_assert(CV_ROOT_RETURN == kBackendRootReturn);

class CvodeBdfBackend final : public IntegratorBackend {
 public:
  CvodeBdfBackend(const BackendSetup& setup, const IntegratorOptions& options) {
    mem_ = CVodeCreate(CV_BDF, setup.ctx);
    if (mem_ == nullptr) throw std::runtime_error("amtcal::plant SundialsIntegrator: CVodeCreate failed");
    // The destructor does not run for a constructor that throws.
    try {
      check_setup(CVodeSetErrHandlerFn(mem_, error_handler_callback, setup.last_message), "CVodeSetErrHandlerFn");
      check_setup(CVodeInit(mem_, rhs_callback, setup.t0_s, setup.y), "CVodeInit");
      check_setup(CVodeSetUserData(mem_, setup.user_data), "CVodeSetUserData");
      check_setup(CVodeSVtolerances(mem_, options.relative_tolerance, setup.abstol), "CVodeSVtolerances");
      check_setup(CVodeSetLinearSolver(mem_, setup.linear_solver, setup.jacobian), "CVodeSetLinearSolver");
      check_setup(CVodeSetJacFn(mem_, jacobian_callback), "CVodeSetJacFn");
      check_setup(CVodeSetMaxNumSteps(mem_, options.max_steps_per_call), "CVodeSetMaxNumSteps");
      check_setup(CVodeSetDeltaGammaMaxLSetup(mem_, options.delta_gamma_max_lsetup), "CVodeSetDeltaGammaMaxLSetup");
      check_setup(CVodeSetMaxOrd(mem_, options.max_order), "CVodeSetMaxOrd");
      check_setup(CVodeSetJacEvalFrequency(mem_, options.jacobian_eval_frequency), "CVodeSetJacEvalFrequency");
      check_setup(CVodeSetLSetupFrequency(mem_, options.lsetup_frequency), "CVodeSetLSetupFrequency");
      check_setup(CVodeSetNonlinConvCoef(mem_, options.nonlinear_convergence_coefficient), "CVodeSetNonlinConvCoef");
      if (options.max_step_s > 0.0) check_setup(CVodeSetMaxStep(mem_, options.max_step_s), "CVodeSetMaxStep");
      if (options.root_count > 0) {
        check_setup(CVodeRootInit(mem_, options.root_count, root_callback), "CVodeRootInit");
        // Root functions of inactive modes are held constant on purpose.
        check_setup(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
      }
    } catch (...) {
      CVodeFree(&mem_);
      throw;
    }
  }
  ~CvodeBdfBackend() override {
    if (mem_ != nullptr) CVodeFree(&mem_);
  }
  CvodeBdfBackend(const CvodeBdfBackend&) = delete;
  CvodeBdfBackend& operator=(const CvodeBdfBackend&) = delete;

  void reinit(double t0_s, N_Vector y) override { check_setup(CVodeReInit(mem_, t0_s, y), "CVodeReInit"); }
  int set_stop_time(double t_stop_s) override { return CVodeSetStopTime(mem_, t_stop_s); }
  int evolve(double t_out_s, N_Vector y, double* t_reached_s) override {
    return CVode(mem_, t_out_s, y, t_reached_s, CV_NORMAL);
  }
  void root_info(int* directions) override { CVodeGetRootInfo(mem_, directions); }
  std::string flag_name(int flag) const override {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'ed
    std::string out = name != nullptr ? std::string(name) : std::string();
    std::free(name);
    return out;
  }
  int current_step(double* h_s) override { return CVodeGetCurrentStep(mem_, h_s); }
  int error_weights(N_Vector w) override { return CVodeGetErrWeights(mem_, w); }
  bool local_errors(N_Vector weights, N_Vector errors) override {
    return CVodeGetErrWeights(mem_, weights) == CV_SUCCESS && CVodeGetEstLocalErrors(mem_, errors) == CV_SUCCESS;
  }
  int last_step(double* h_s) override { return CVodeGetLastStep(mem_, h_s); }
  SolverStats counters() override {
    SolverStats s;
    long v = 0;
    if (CVodeGetNumSteps(mem_, &v) == CV_SUCCESS) s.steps = v;
    if (CVodeGetNumRhsEvals(mem_, &v) == CV_SUCCESS) s.rhs_evaluations = v;
    if (CVodeGetNumLinRhsEvals(mem_, &v) == CV_SUCCESS) s.rhs_evaluations += v;
    if (CVodeGetNumJacEvals(mem_, &v) == CV_SUCCESS) s.jacobian_evaluations = v;
    if (CVodeGetNumLinSolvSetups(mem_, &v) == CV_SUCCESS) s.linear_solver_setups = v;
    if (CVodeGetNumNonlinSolvIters(mem_, &v) == CV_SUCCESS) s.nonlinear_iterations = v;
    if (CVodeGetNumErrTestFails(mem_, &v) == CV_SUCCESS) s.error_test_failures = v;
    if (CVodeGetNumNonlinSolvConvFails(mem_, &v) == CV_SUCCESS) s.convergence_failures = v;
    return s;
  }

 private:
  void* mem_ = nullptr;
};

}  // namespace

std::unique_ptr<IntegratorBackend> make_cvode_bdf_backend(const BackendSetup& setup, const IntegratorOptions& options) {
  return std::make_unique<CvodeBdfBackend>(setup, options);
}

}  // namespace amtcal::plant
