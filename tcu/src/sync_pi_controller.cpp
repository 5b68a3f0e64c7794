#include "amtcal/tcu/sync_pi_controller.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

void sync_pi_init(SyncPiState& state) { pi_init(state.pi); }

SyncValveCurrents sync_pi_step(SyncPiState& state, const SyncPiParams& params, const SyncValveParams& valves,
                               ValveChannel main_valve, float main_direction, float position_mm, float target_mm) {
  const float d = (main_direction < 0.0F) ? -1.0F : 1.0F;
  const float e = finite_or(d * (target_mm - position_mm), 0.0F);
  const PiParams pi{params.kp_per_mm, params.ki_per_mm_s, -1.0F, 1.0F};
  const float u = pi_step(state.pi, pi, e, 0.0F);
  const float main_A = (u > 0.0F) ? (u * params.current_span_A) : 0.0F;
  const float opposite_A = (u < 0.0F) ? (-u * params.current_span_A) : 0.0F;
  return compose_valve_currents(valves, main_valve, main_A, opposite_A);
}

}  // namespace tcu
}  // namespace amtcal
