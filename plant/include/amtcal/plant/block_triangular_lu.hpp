// LU factorization of a small dense matrix that exploits its block-triangular structure.
//
// The plant's Newton matrix I − gamma J is mostly zeros and reducible: the coils and switch
// valves feed the hydraulics without feedback, the hydraulics feed the driveline (cone and clutch
// torques) but no driveline state enters a hydraulic derivative. factor() finds that structure
// from the exact zeros of the matrix itself (CVODE's difference-quotient Jacobian gives exact
// zeros where a derivative does not depend on a state): the strongly connected components of
// the graph "row i needs column j" (Tarjan), ordered so that every block depends only on blocks
// before it. Each diagonal block gets an LU with partial pivoting inside the block; solve() is a
// block forward substitution with the off-diagonal nonzeros kept as a sparse list. A matrix
// without such structure is one block: the ordinary dense LU with partial pivoting. No
// assumption about the model is built in, so a model change cannot make it wrong.
#ifndef AMTCAL_PLANT_BLOCK_TRIANGULAR_LU_HPP
#define AMTCAL_PLANT_BLOCK_TRIANGULAR_LU_HPP

#include <Eigen/Core>
#include <vector>

namespace amtcal::plant {

class BlockTriangularLu {
 public:
  explicit BlockTriangularLu(int n);

  /// Factors the column-major n×n matrix at `a`. Returns false when a diagonal block is singular.
  bool factor(const double* a);
  /// Same, for a matrix known to have the zeros of the last factored one (I − gamma J with the
  /// same J): skips the search for its structure. Non-zeros outside it would be ignored.
  bool refactor(const double* a);
  /// Solves A x = b in place (x holds b on entry). Only after a successful factor().
  void solve(double* x) const;

  /// Sizes of the diagonal blocks, in solution order (for tests and statistics).
  std::vector<int> block_sizes() const;

 private:
  int n_;
  Eigen::MatrixXd lu_;                   ///< permuted matrix; diagonal blocks hold their L\U
  std::vector<int> perm_;                ///< permuted index -> original index
  std::vector<int> block_start_;         ///< first permuted index of each block, plus n
  std::vector<int> pivot_;               ///< row swapped with row k at step k (permuted, inside k's block)
  std::vector<int> off_start_;           ///< per block: first entry in off_* (plus the end)
  std::vector<int> off_row_, off_col_;   ///< permuted indices of the nonzeros left of the diagonal blocks
  std::vector<std::size_t> off_source_;  ///< where each of them is in the caller's column-major matrix
  std::vector<double> off_val_;
  mutable std::vector<double> work_;
  // Tarjan scratch
  std::vector<int> index_, low_, stack_;
  std::vector<char> on_stack_;
  std::vector<unsigned char> pattern_;  ///< nonzero pattern of the last factored matrix
  bool pattern_valid_ = false;

  bool same_pattern_as_last(const double* a);
  void plan(const double* a);  ///< blocks, ordering and coupling list for a's pattern
  void order_blocks(const double* a);
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_BLOCK_TRIANGULAR_LU_HPP
