// Internal: the C callbacks both SUNDIALS backends are given, and their user data.
#ifndef AMTCAL_PLANT_SRC_SUNDIALS_CALLBACKS_HPP
#define AMTCAL_PLANT_SRC_SUNDIALS_CALLBACKS_HPP

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>

#include "amtcal/plant/ode_system.hpp"

namespace amtcal::plant {

class ColouredJacobian;
class IntegratorBackend;

/// The callbacks' user data: the model, and the Jacobian with the integrator state it needs.
struct CallbackData {
  OdeSystem* system = nullptr;
  ColouredJacobian* jacobian = nullptr;
  IntegratorBackend* backend = nullptr;  ///< current step and error weights for the Jacobian
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
int root_callback(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data);
int jacobian_callback(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data, N_Vector tmp1,
                      N_Vector tmp2, N_Vector tmp3);
/// CVODE and ARKODE report errors through this handler instead of printing to stderr; the text
/// is kept (eh_data: a std::string) and returned with the failure.
void error_handler_callback(int error_code, const char* module, const char* function, char* msg, void* eh_data);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_SUNDIALS_CALLBACKS_HPP
