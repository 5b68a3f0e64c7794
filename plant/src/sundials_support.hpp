// Internal: ownership of SUNDIALS objects (each handle frees its object with the matching
// SUNDIALS call) and the one way a failed SUNDIALS setup call is reported.
#ifndef AMTCAL_PLANT_SRC_SUNDIALS_SUPPORT_HPP
#define AMTCAL_PLANT_SRC_SUNDIALS_SUPPORT_HPP

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace amtcal::plant {

struct SunContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct NVectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct SunMatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SunLinearSolverFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};

using UniqueSunContext = std::unique_ptr<std::remove_pointer_t<SUNContext>, SunContextFree>;
using UniqueNVector = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorFree>;
using UniqueSunMatrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, SunMatrixFree>;
using UniqueSunLinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SunLinearSolverFree>;

/// SUNDIALS setup calls fail only on a programming or resource error: thrown, never a simulation result.
inline void check_setup(int flag, const char* what) {
  if (flag < 0) {
    throw std::runtime_error(std::string("amtcal::plant SUNDIALS setup failed in ") + what + " (flag " +
                             std::to_string(flag) + ")");
  }
}

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_SUNDIALS_SUPPORT_HPP
