// Internal: the block-triangular LU (amtcal/plant/block_triangular_lu.hpp) as a SUNDIALS custom
// direct linear solver for the dense Newton matrices of CVODE and ARKODE.
#ifndef AMTCAL_PLANT_SRC_BLOCK_LU_LINEAR_SOLVER_HPP
#define AMTCAL_PLANT_SRC_BLOCK_LU_LINEAR_SOLVER_HPP

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace amtcal::plant {

/// An n×n solver; nullptr when SUNDIALS cannot allocate it. It looks for a new pattern of zeros
/// only when *jacobian_evaluations has changed since its last setup (I − gamma J of a re-used
/// Jacobian has the same zeros); the counter must outlive the solver.
SUNLinearSolver make_block_lu_solver(SUNContext ctx, int n, const long* jacobian_evaluations);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_BLOCK_LU_LINEAR_SOLVER_HPP
