// The thesis's baseline synchronizer position controller (Table 3.7, Fig. 3.25 a): a PI on
// the position error in the gear's frame, e = d (s_target - s_actual), output u in [-1, 1];
// u > 0 drives the main valve, u < 0 the opposite valve (the same valve stage as the ASMC).
#ifndef AMTCAL_TCU_SYNC_PI_CONTROLLER_HPP
#define AMTCAL_TCU_SYNC_PI_CONTROLLER_HPP

#include "amtcal/tcu/pi_controller.hpp"
#include "amtcal/tcu/sync_valves.hpp"

// struct SyncPiParams, generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/sync_pi_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct SyncPiState {
  PiState pi;
};

void sync_pi_init(SyncPiState& state);

/// position_mm / target_mm in the sensor frame; main_direction as in AsmcInputs.
SyncValveCurrents sync_pi_step(SyncPiState& state, const SyncPiParams& params, const SyncValveParams& valves,
                               ValveChannel main_valve, float main_direction, float position_mm, float target_mm);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SYNC_PI_CONTROLLER_HPP
