// Internal: SUNDIALS serial vectors and dense matrices whose hottest kernels are Eigen's
// vectorized expressions on the same storage (the objects stay SUNDIALS's own types).
#ifndef AMTCAL_PLANT_SRC_EIGEN_KERNELS_HPP
#define AMTCAL_PLANT_SRC_EIGEN_KERNELS_HPP

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>

namespace amtcal::plant {

/// Replaces the vector kernels CVODE and ARKODE call most. Call it on the state vector before
/// the integrator is created: the integrator clones its work vectors from it, and clones copy
/// the ops table.
void use_eigen_vector_kernels(N_Vector v);

/// An n×n SUNMATRIX_DENSE with Eigen copy, zero and "scale and add identity" kernels (its clones
/// too). nullptr when SUNDIALS cannot allocate it.
SUNMatrix make_eigen_dense_matrix(sunindextype n, SUNContext ctx);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_EIGEN_KERNELS_HPP
