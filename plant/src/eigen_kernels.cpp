#include "eigen_kernels.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Core>
#include <cmath>

namespace amtcal::plant {

namespace {

// The dense SUNMatrix of SUNDIALS with two of its kernels replaced by Eigen's vectorized ones:
// copy (CVODE saves / restores the Jacobian at every linear-solver setup) and "scale and add
// identity" (forms I − gamma J). callgrind: the SUNDIALS versions cost ~25 k instructions each
// for a 28×28 matrix, 19 % of the plant's run time. The matrix stays a SUNMATRIX_DENSE with the
// same column-major storage, so CVODE's difference-quotient Jacobian still works on it.
int dense_copy_eigen(SUNMatrix a, SUNMatrix b) {
  const auto rows = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(a));
  const auto cols = static_cast<Eigen::Index>(SUNDenseMatrix_Columns(a));
  if (SUNDenseMatrix_Rows(b) != rows || SUNDenseMatrix_Columns(b) != cols) return SUNMAT_ILL_INPUT;
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(b), rows, cols) =
      Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(a), rows, cols);
  return SUNMAT_SUCCESS;
}

int dense_zero_eigen(SUNMatrix a) {
  Eigen::Map<Eigen::ArrayXd>(SUNDenseMatrix_Data(a), static_cast<Eigen::Index>(SUNDenseMatrix_LData(a))).setZero();
  return SUNMAT_SUCCESS;
}

int dense_scale_add_identity_eigen(sunrealtype c, SUNMatrix a) {
  const auto rows = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(a));
  const auto cols = static_cast<Eigen::Index>(SUNDenseMatrix_Columns(a));
  Eigen::Map<Eigen::MatrixXd> m(SUNDenseMatrix_Data(a), rows, cols);
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}

SUNMatrix clone_dense_eigen(SUNMatrix a) { return make_eigen_dense_matrix(SUNDenseMatrix_Rows(a), a->sunctx); }

// Vector kernels CVODE calls most (callgrind: N_VLinearSum_Serial and N_VWSqrSumLocal_Serial,
// 18 % of the run), replaced by Eigen's vectorized expressions on the same serial storage.
// NV_DATA_S / NV_LENGTH_S read the serial vector's fields directly: N_VGetArrayPointer and
// N_VGetLength are two indirect calls each, a third of these kernels' cost at n = 28.
Eigen::Map<Eigen::ArrayXd> as_array(N_Vector v) {
  return Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(v), static_cast<Eigen::Index>(NV_LENGTH_S(v)));
}

void linear_sum_eigen(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  as_array(z) = a * as_array(x) + b * as_array(y);  // coefficient-wise: z may alias x or y
}

void scale_eigen(sunrealtype c, N_Vector x, N_Vector z) { as_array(z) = c * as_array(x); }

// z = sum c_i X_i (ARKODE's stage right-hand sides and solution updates), one pass per term
// instead of SUNDIALS's fallback chain of scale and linear sums. SUNDIALS allows z to be X[0]
// only (its own fallback overwrites z first), which the first term handles.
int linear_combination_eigen(int nvec, sunrealtype* c, N_Vector* x, N_Vector z) {
  if (nvec < 1) return -1;
  auto out = as_array(z);
  out = c[0] * as_array(x[0]);
  for (int i = 1; i < nvec; ++i) out += c[i] * as_array(x[i]);
  return 0;
}

sunrealtype wsqrsum_eigen(N_Vector x, N_Vector w) { return (as_array(x) * as_array(w)).square().sum(); }

sunrealtype wrmsnorm_eigen(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum_eigen(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}

// The element-wise kernels of CVODE's error weights (every step) and Newton updates.
void const_eigen(sunrealtype c, N_Vector z) { as_array(z).setConstant(c); }
void abs_eigen(N_Vector x, N_Vector z) { as_array(z) = as_array(x).abs(); }
void inv_eigen(N_Vector x, N_Vector z) { as_array(z) = as_array(x).inverse(); }
void add_const_eigen(N_Vector x, sunrealtype b, N_Vector z) { as_array(z) = as_array(x) + b; }
void prod_eigen(N_Vector x, N_Vector y, N_Vector z) { as_array(z) = as_array(x) * as_array(y); }

}  // namespace

void use_eigen_vector_kernels(N_Vector v) {
  v->ops->nvlinearcombination = linear_combination_eigen;
  v->ops->nvconst = const_eigen;
  v->ops->nvabs = abs_eigen;
  v->ops->nvinv = inv_eigen;
  v->ops->nvaddconst = add_const_eigen;
  v->ops->nvprod = prod_eigen;
  v->ops->nvlinearsum = linear_sum_eigen;
  v->ops->nvscale = scale_eigen;
  v->ops->nvwsqrsumlocal = wsqrsum_eigen;
  v->ops->nvwrmsnorm = wrmsnorm_eigen;
}

SUNMatrix make_eigen_dense_matrix(sunindextype n, SUNContext ctx) {
  SUNMatrix m = SUNDenseMatrix(n, n, ctx);
  if (m == nullptr) return nullptr;
  m->ops->copy = dense_copy_eigen;
  m->ops->scaleaddi = dense_scale_add_identity_eigen;
  m->ops->zero = dense_zero_eigen;
  m->ops->clone = clone_dense_eigen;  // CVODE's saved Jacobian gets the same kernels
  return m;
}

}  // namespace amtcal::plant
