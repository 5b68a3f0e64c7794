// Internal: the two SUNDIALS integrators SundialsIntegrator can drive, behind one interface.
// A backend owns its integrator memory and nothing else: the vectors, matrix and linear solver
// belong to SundialsIntegrator and outlive it.
#ifndef AMTCAL_PLANT_SRC_INTEGRATOR_BACKEND_HPP
#define AMTCAL_PLANT_SRC_INTEGRATOR_BACKEND_HPP

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <string>

#include "amtcal/plant/sundials_integrator.hpp"

namespace amtcal::plant {

/// evolve()'s flag after a stop at a root (CV_ROOT_RETURN == ARK_ROOT_RETURN); the stop-time
/// return is positive too, failures are negative.
constexpr int kBackendRootReturn = 2;

/// What a backend is created with (all owned by the caller).
struct BackendSetup {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;       ///< state, initial value at t0_s
  N_Vector abstol = nullptr;  ///< one absolute tolerance per state
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* user_data = nullptr;            ///< handed to the callbacks (sundials_callbacks.hpp)
  std::string* last_message = nullptr;  ///< receives the solver's error messages
  double t0_s = 0.0;
};

class IntegratorBackend {
 public:
  virtual ~IntegratorBackend() = default;
  /// A full re-initialization at (t0, y): new first step, new Jacobian, counters restart.
  virtual void reinit(double t0_s, N_Vector y) = 0;
  virtual int set_stop_time(double t_stop_s) = 0;
  /// Integrates towards t_out_s (normal mode); returns the solver's flag.
  virtual int evolve(double t_out_s, N_Vector y, double* t_reached_s) = 0;
  /// After a root return: the direction of every root function's sign change.
  virtual void root_info(int* directions) = 0;
  /// The solver's name of a return flag ("" if it has none).
  virtual std::string flag_name(int flag) const = 0;
  virtual int current_step(double* h_s) = 0;
  virtual int error_weights(N_Vector w) = 0;
  /// Error weights and estimated local errors of the last step; false if either is unavailable.
  virtual bool local_errors(N_Vector weights, N_Vector errors) = 0;
  virtual int last_step(double* h_s) = 0;
  /// The counters of the current run (reset by reinit()); roots, re-inits and the Jacobian's own
  /// counters are SundialsIntegrator's.
  virtual SolverStats counters() = 0;
};

/// CVODE, variable-order BDF (IntegrationMethod::CvodeBdf).
std::unique_ptr<IntegratorBackend> make_cvode_bdf_backend(const BackendSetup& setup, const IntegratorOptions& options);
/// ARKODE ARKStep, fully implicit (E)SDIRK (IntegrationMethod::ArkodeDirk).
std::unique_ptr<IntegratorBackend> make_arkode_dirk_backend(const BackendSetup& setup,
                                                            const IntegratorOptions& options);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_INTEGRATOR_BACKEND_HPP
