// The TCU as one object with a fixed 1 ms step: TcuState holds everything that persists
// between steps (no global mutable state), TcuCalibration everything tunable (read only).
//
// Today the step runs the basic functions that exist — input conditioning and the safe
// output — and commands the de-energized safe state. The actuator controllers (issue 4)
// and the shift management (issue 5) plug in between conditioning and output.
#ifndef AMTCAL_TCU_TCU_HPP
#define AMTCAL_TCU_TCU_HPP

#include <cstdint>

#include "amtcal/tcu/input_conditioning.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

/// Tunable data the TCU reads but never writes. Filled from generated constant tables on
/// target and from calibration files in SiL.
/// The controllers' parameters join it as they are built (issues 4 and 5).
struct TcuCalibration {};

constexpr TcuCalibration default_calibration() { return TcuCalibration{}; }

struct TcuState {
  uint32_t step_count;  ///< steps since init, saturating (1 step = 1 ms)
  InputConditioningState inputs;
  SensorInputs conditioned;  ///< this step's sensors after conditioning (telemetry)
};

void tcu_init(TcuState& state);

/// One 1 ms step. Never fails: any doubt ends in safe outputs.
TcuOutputs tcu_step(TcuState& state, const TcuCalibration& calibration, const TcuInputs& inputs);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_TCU_HPP
