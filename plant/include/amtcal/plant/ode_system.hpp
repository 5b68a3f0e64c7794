// What an integrator integrates: a piecewise-smooth ODE with event functions.
#ifndef AMTCAL_PLANT_ODE_SYSTEM_HPP
#define AMTCAL_PLANT_ODE_SYSTEM_HPP

#include <vector>

namespace amtcal::plant {

/// A piecewise-smooth ODE x' = f(t, x) with root (event) functions g(t, x).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// Writes x'. Returns 0 on success, > 0 for a recoverable failure (the integrator retries with a
  /// smaller step, e.g. on a non-finite value), < 0 for an unrecoverable one.
  virtual int rhs(double t, const double* x, double* xdot) = 0;
  /// Writes the event functions; a sign change of g[i] is an event.
  virtual void roots(double t, const double* x, double* g) = 0;
  /// Which derivatives may depend on which states, in any mode: column-major n×n, 1 = may be
  /// nonzero. Empty (the default): unknown, every Jacobian is dense.
  virtual std::vector<unsigned char> jacobian_structure() const { return {}; }
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_ODE_SYSTEM_HPP
