#include "sundials_callbacks.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <string>

#include "coloured_jacobian.hpp"
#include "integrator_backend.hpp"

namespace amtcal::plant {

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  return static_cast<CallbackData*>(user_data)->system->rhs(t, NV_DATA_S(y), NV_DATA_S(ydot));
}

int root_callback(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
  static_cast<CallbackData*>(user_data)->system->roots(t, NV_DATA_S(y), gout);
  return 0;
}

// The Jacobian is computed here rather than by the solvers' own difference quotients: coloured
// columns, and the linear solver learns when it is new (ColouredJacobian::evaluations).
int jacobian_callback(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data, N_Vector tmp1, N_Vector,
                      N_Vector) {
  auto* data = static_cast<CallbackData*>(user_data);
  sunrealtype h = 0.0;
  if (data->backend->current_step(&h) != 0) return -1;
  if (data->backend->error_weights(tmp1) != 0) return -1;
  const double fnorm = N_VWrmsNorm(fy, tmp1);
  // y is perturbed in place and restored, as CVODE does.
  return data->jacobian->evaluate(t, h, fnorm, NV_DATA_S(y), NV_DATA_S(fy), NV_DATA_S(tmp1), SUNDenseMatrix_Data(jac));
}

void error_handler_callback(int error_code, const char* module, const char* function, char* msg, void* eh_data) {
  auto* message = static_cast<std::string*>(eh_data);
  *message = std::string(module) + "::" + function + " (" + std::to_string(error_code) + "): " + msg;
}

}  // namespace amtcal::plant
