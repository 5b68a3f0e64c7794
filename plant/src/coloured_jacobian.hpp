// Internal: the difference-quotient Jacobian of an OdeSystem, with CVODE's own increments and,
// when the system declares which derivatives may depend on which states, coloured columns
// (Curtis-Powell-Reid): one right-hand side per group of structurally independent columns
// instead of one per column. The declared structure is checked against a dense Jacobian after
// every (re)initialization; while it does not hold, every Jacobian is dense.
#ifndef AMTCAL_PLANT_SRC_COLOURED_JACOBIAN_HPP
#define AMTCAL_PLANT_SRC_COLOURED_JACOBIAN_HPP

#include <cstddef>
#include <vector>

#include "amtcal/plant/ode_system.hpp"

namespace amtcal::plant {

/// Greedy colouring in column order: a column joins the first group none of whose columns has a
/// possible nonzero in one of its rows. `structure` is column-major n×n, 1 = may be nonzero.
std::vector<std::vector<int>> colour_columns(const std::vector<unsigned char>& structure, std::size_t n);

class ColouredJacobian {
 public:
  /// use_structure: colour by system.jacobian_structure() (ignored when it is not n×n).
  ColouredJacobian(OdeSystem& system, int n, bool use_structure);

  /// Writes J(t, y) column-major into `jac`. h: the integrator's current step, ewt: its error
  /// weights, fnorm: ||f(t, y)||_wrms with them. y is perturbed in place and restored exactly.
  /// Returns the system's rhs flag when an evaluation fails, else 0.
  int evaluate(double t, double h, double fnorm, double* y, const double* fy, const double* ewt, double* jac);
  /// The next Jacobian is dense and checks the declared structure again (after a re-initialization:
  /// a new mode may couple differently).
  void recheck_structure() { structure_checked_ = false; }

  /// Jacobians evaluated so far (a linear solver re-plans its structure only after a new one).
  const long& evaluations() const { return evaluations_; }
  long rhs_evaluations() const { return rhs_evaluations_; }
  long structure_violations() const { return structure_violations_; }
  long colour_count() const { return static_cast<long>(colours_.size()); }

 private:
  int dense(double t, double* y, const double* f0, double* jac);
  int coloured(double t, double* y, const double* f0, double* jac);

  OdeSystem* system_;
  std::size_t n_;
  std::vector<double> work_;  ///< f(y + inc), then the saved y
  std::vector<double> increment_;
  std::vector<unsigned char> structure_;  ///< declared structure; empty: unknown, always dense
  std::vector<std::vector<int>> colours_;
  bool structure_checked_ = false;
  bool structure_holds_ = false;
  long evaluations_ = 0;
  long rhs_evaluations_ = 0;
  long structure_violations_ = 0;
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_COLOURED_JACOBIAN_HPP
