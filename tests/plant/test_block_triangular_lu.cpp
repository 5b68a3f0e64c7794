// BlockTriangularLu against Eigen's dense LU: a matrix whose block-lower-triangular structure is
// hidden by a symmetric permutation must be split into exactly those blocks (in an order where
// every block follows the blocks it depends on) and solved to rounding; a matrix without
// structure is one block; a singular diagonal block is reported.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "amtcal/plant/block_triangular_lu.hpp"

using namespace amtcal::plant;

namespace {
// Block lower triangular with the given block sizes: random diagonal blocks (shifted to be
// regular), random couplings from every block to about half of the earlier blocks.
Eigen::MatrixXd block_lower_triangular(const std::vector<int>& sizes, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = std::accumulate(sizes.begin(), sizes.end(), 0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  int s = 0;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    const int m = sizes[b];
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) a(s + i, s + j) = u(rng) + (i == j ? 3.0 : 0.0);
    }
    int t = 0;
    for (std::size_t c = 0; c < b; ++c) {
      if (c % 2 == b % 2) a(s, t) = u(rng);  // one coupling entry into block c
      t += sizes[c];
    }
    s += m;
  }
  return a;
}

Eigen::VectorXd solve_with(BlockTriangularLu& lu, const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  EXPECT_TRUE(lu.factor(a.data()));
  Eigen::VectorXd x = b;
  lu.solve(x.data());
  return x;
}
}  // namespace

TEST(BlockTriangularLu, FindsTheHiddenBlocksAndSolvesLikeADenseLu) {
  std::mt19937 rng(7);
  const std::vector<int> sizes = {3, 1, 5, 2, 1, 4};
  const Eigen::MatrixXd blocked = block_lower_triangular(sizes, rng);
  const int n = static_cast<int>(blocked.rows());
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  std::shuffle(p.begin(), p.end(), rng);
  Eigen::MatrixXd a(n, n);  // a = P blocked P^T: structure no longer visible
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]) = blocked(i, j);
  }
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -2.0, 3.0);
  BlockTriangularLu lu(n);
  const Eigen::VectorXd x = solve_with(lu, a, b);
  const Eigen::VectorXd expected = a.partialPivLu().solve(b);
  EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm());
  std::vector<int> found = lu.block_sizes();
  std::vector<int> want = sizes;
  std::sort(found.begin(), found.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(found, want);
  // A second matrix with the same pattern (cached plan) and other values.
  const Eigen::MatrixXd a2 = 2.0 * a + (a.array().abs() > 0.0).cast<double>().matrix() * 0.1;
  const Eigen::VectorXd x2 = solve_with(lu, a2, b);
  const Eigen::VectorXd expected2 = a2.partialPivLu().solve(b);
  EXPECT_LT((x2 - expected2).norm(), 1e-12 * expected2.norm());
}

TEST(BlockTriangularLu, AFullMatrixIsOneBlockAndNeedsPivoting) {
  Eigen::MatrixXd a(3, 3);
  a << 0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.5, 2.0;  // zero leading entry: fails without pivoting
  const Eigen::Vector3d b(1.0, 2.0, 3.0);
  BlockTriangularLu lu(3);
  const Eigen::VectorXd x = solve_with(lu, a, b);
  EXPECT_LT((a * x - b).norm(), 1e-14);
  EXPECT_EQ(lu.block_sizes(), std::vector<int>{3});
}

TEST(BlockTriangularLu, ASingularDiagonalBlockIsReported) {
  Eigen::MatrixXd a(3, 3);
  a << 1.0, 0.0, 0.0, 4.0, 1.0, 2.0, 1.0, 2.0, 4.0;  // block {1, 2} is singular
  BlockTriangularLu lu(3);
  EXPECT_FALSE(lu.factor(a.data()));
}
