// Robust exact differentiator (Levant), thesis eq. 3.11-3.14: a super-twisting observer whose
// state e~ tracks the signal e, so that its rate e^ is the derivative of e:
//   eps = e~ - e (3.12),  e^ = nu - theta |eps|^(1/2) sign(eps) (3.13),  nu' = -psi sign(eps) (3.14),
//   e~' = e^ (3.11).
// Exact (in continuous time) for signals with |e''| <= L when psi > L; Levant's usual choice is
// psi = 1.1 L, theta = 1.5 sqrt(L). Discretized with explicit Euler at the 1 ms step; the
// accuracy is then O(L Ts) without noise and O(sqrt(L * noise)) with bounded noise.
#ifndef AMTCAL_TCU_ROBUST_DIFFERENTIATOR_HPP
#define AMTCAL_TCU_ROBUST_DIFFERENTIATOR_HPP

// struct RobustDifferentiatorParams (psi in [unit of e]/s^2, theta in [unit of e]^(1/2)/s), generated
// from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/robust_differentiator_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct RobustDifferentiatorState {
  float e_tilde;  ///< e~, the observer's copy of e
  float nu;       ///< nu, integral part = derivative estimate after convergence
  bool started;   ///< false until the first sample has seeded e~
};

void robust_differentiator_init(RobustDifferentiatorState& state);

/// Takes the sample e, returns the derivative estimate e^ ([unit of e]/s). The first sample
/// after init seeds e~ = e and returns 0 (no start-up jump).
float robust_differentiator_step(RobustDifferentiatorState& state, const RobustDifferentiatorParams& params, float e);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_ROBUST_DIFFERENTIATOR_HPP
