#include "coloured_jacobian.hpp"

#include <sundials/sundials_types.h>

#include <algorithm>
#include <cmath>

namespace amtcal::plant {

std::vector<std::vector<int>> colour_columns(const std::vector<unsigned char>& structure, std::size_t n) {
  std::vector<std::vector<int>> groups;
  std::vector<std::vector<unsigned char>> rows_used;
  for (std::size_t j = 0; j < n; ++j) {
    const unsigned char* nz = structure.data() + j * n;
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
      bool clash = false;
      for (std::size_t i = 0; i < n && !clash; ++i) clash = nz[i] != 0 && rows_used[g][i] != 0;
      if (!clash) break;
    }
    if (g == groups.size()) {
      groups.emplace_back();
      rows_used.emplace_back(n, 0);
    }
    groups[g].push_back(static_cast<int>(j));
    for (std::size_t i = 0; i < n; ++i) rows_used[g][i] = static_cast<unsigned char>(rows_used[g][i] | nz[i]);
  }
  return groups;
}

ColouredJacobian::ColouredJacobian(OdeSystem& system, int n, bool use_structure)
    : system_(&system), n_(static_cast<std::size_t>(n)), work_(2 * n_), increment_(n_) {
  if (use_structure) {
    structure_ = system.jacobian_structure();
    if (structure_.size() == n_ * n_) {
      colours_ = colour_columns(structure_, n_);
    } else {
      structure_.clear();  // unknown: always dense
    }
  }
}

// CVODE's own increments (cvLsDenseDQJac):
// inc_j = max(sqrt(uround) |y_j|, min_inc / ewt_j), min_inc = 1000 |h| uround n ||f||_wrms.
// Computed here rather than left to CVODE so that the linear solver learns when the Jacobian
// (and so possibly its pattern of zeros) is new; CVODE re-uses one Jacobian for about ten
// linear-solver setups.
int ColouredJacobian::evaluate(double t, double h, double fnorm, double* y, const double* fy, const double* ewt,
                               double* jac) {
  ++evaluations_;
  const std::size_t n = n_;
  const double uround = SUN_UNIT_ROUNDOFF;
  const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * static_cast<double>(n) * fnorm : 1.0;
  for (std::size_t j = 0; j < n; ++j) {
    increment_[j] = std::max(std::sqrt(uround) * std::abs(y[j]), min_inc / ewt[j]);
    work_[n + j] = y[j];
  }
  const bool use_colours = !colours_.empty() && structure_checked_ && structure_holds_;
  return use_colours ? coloured(t, y, fy, jac) : dense(t, y, fy, jac);
}

// One RHS per column; also checks that every nonzero lies inside the declared structure.
int ColouredJacobian::dense(double t, double* y, const double* f0, double* jac) {
  const std::size_t n = n_;
  double* f1 = work_.data();
  for (std::size_t j = 0; j < n; ++j) {
    const double y_j = y[j];
    y[j] = y_j + increment_[j];
    ++rhs_evaluations_;
    const int flag = system_->rhs(t, y, f1);
    y[j] = y_j;
    if (flag != 0) return flag;
    const double inv = 1.0 / increment_[j];
    double* col = jac + j * n;
    for (std::size_t i = 0; i < n; ++i) col[i] = (f1[i] - f0[i]) * inv;
  }
  if (!structure_.empty()) {
    bool holds = true;
    for (std::size_t k = 0; k < n * n && holds; ++k) holds = jac[k] == 0.0 || structure_[k] != 0;
    structure_holds_ = holds;
    if (!holds) ++structure_violations_;
    structure_checked_ = true;
  }
  return 0;
}

// One RHS per colour: every column of the group perturbed at once.
int ColouredJacobian::coloured(double t, double* y, const double* f0, double* jac) {
  const std::size_t n = n_;
  double* f1 = work_.data();
  std::fill(jac, jac + n * n, 0.0);
  for (const std::vector<int>& group : colours_) {
    for (int j : group) y[j] += increment_[static_cast<std::size_t>(j)];
    ++rhs_evaluations_;
    const int flag = system_->rhs(t, y, f1);
    // Restore exactly (y + inc − inc need not round back to y).
    for (int j : group) y[j] = work_[n + static_cast<std::size_t>(j)];
    if (flag != 0) return flag;
    for (int j : group) {
      const auto js = static_cast<std::size_t>(j);
      const unsigned char* nz = structure_.data() + js * n;
      double* col = jac + js * n;
      const double inv = 1.0 / increment_[js];
      for (std::size_t i = 0; i < n; ++i) {
        if (nz[i] != 0) col[i] = (f1[i] - f0[i]) * inv;
      }
    }
  }
  return 0;
}

}  // namespace amtcal::plant
