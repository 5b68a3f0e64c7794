#include "amtcal/tcu/sync_valves.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

SyncValveCurrents compose_valve_currents(const SyncValveParams& params, ValveChannel main, float main_A,
                                         float opposite_A) {
  // clip [0, inf) of Fig. 3.6, then i0 offset and the valve limit
  const float i_main = clamp(params.opening_current_A + clamp(finite_or(main_A, 0.0F), 0.0F, params.max_current_A),
                             0.0F, params.max_current_A);
  const float i_opp = clamp(params.opening_current_A + clamp(finite_or(opposite_A, 0.0F), 0.0F, params.max_current_A),
                            0.0F, params.max_current_A);
  return (main == ValveChannel::Pcv1) ? SyncValveCurrents{i_main, i_opp} : SyncValveCurrents{i_opp, i_main};
}

}  // namespace tcu
}  // namespace amtcal
