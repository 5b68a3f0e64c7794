#include "block_lu_linear_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>

#include "amtcal/plant/block_triangular_lu.hpp"

namespace amtcal::plant {

namespace {

struct BlockLuContent {
  explicit BlockLuContent(int n) : lu(n) {}
  BlockTriangularLu lu;
  const long* jacobian_evaluations = nullptr;
  long planned_for_jacobian = -1;
};

BlockLuContent* block_lu(SUNLinearSolver s) { return static_cast<BlockLuContent*>(s->content); }

}  // namespace

SUNLinearSolver make_block_lu_solver(SUNContext ctx, int n, const long* jacobian_evaluations) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (s == nullptr) return nullptr;
  auto* content = new BlockLuContent(n);  // owned by the solver, deleted in its free op
  content->jacobian_evaluations = jacobian_evaluations;
  s->content = content;
  s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  s->ops->initialize = [](SUNLinearSolver) { return SUNLS_SUCCESS; };
  s->ops->setup = [](SUNLinearSolver solver, SUNMatrix m) {
    // Singular block: recoverable, the integrator retries with a smaller step.
    BlockLuContent* c = block_lu(solver);
    const bool new_jacobian = c->planned_for_jacobian != *c->jacobian_evaluations;
    c->planned_for_jacobian = *c->jacobian_evaluations;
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

}  // namespace amtcal::plant
