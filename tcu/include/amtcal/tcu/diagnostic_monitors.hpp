// The TCU's fault monitors: each looks at this step's conditioned inputs (and the previous
// step's commands) and reports Prefailed / Prepassed (or Failed / Passed for results that
// are already time-qualified) for its diagnostic event; the event manager (dem) debounces.
// A monitor whose enable condition does not hold reports nothing.
//
//  * position sensors (gear / gate / clutch): electrical range, and rate of change;
//  * speed plausibility: with a gear engaged and no shift running, n1 against n2 * ratio;
//  * accumulator pressure below the shift threshold (also an immediate shift inhibit);
//  * valve coils: open circuit (current commanded, none flows) and short circuit
//    (current far above the command or above the driver's limit);
//  * shift not finished in time;
//  * CAN: message timeouts per sending ECU, and frames rejected by E2E / range checks;
//  * 1 ms step overrun (flag from the scheduler of the board-support layer);
//  * non-finite sensor values replaced by input conditioning.
#ifndef AMTCAL_TCU_DIAGNOSTIC_MONITORS_HPP
#define AMTCAL_TCU_DIAGNOSTIC_MONITORS_HPP

#include <cstdint>

#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/diagnostic_events.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

constexpr uint32_t kPositionSensorCount = 3U;  ///< gear, gate, clutch
constexpr uint32_t kValveCount = 3U;           ///< PCV1, PCV2, clutch valve

}  // namespace tcu
}  // namespace amtcal

// struct DiagnosticMonitorParams and constexpr default_diagnostic_monitor_params(), generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/diagnostic_monitor_params_struct.hpp"
#include "amtcal/tcu/schema/monitors_defaults.hpp"

namespace amtcal {
namespace tcu {

struct DiagnosticMonitorInputs {
  SensorInputs sensors;                ///< after input conditioning
  float valve_command_A[kValveCount];  ///< current set points of the previous step (PCV1, PCV2, clutch)
  Gear engaged_gear;                   ///< as the state machine knows it
  bool shift_active;                   ///< a shift is running
  uint16_t shift_elapsed_ms;           ///< since the shift started
  bool shift_finished;                 ///< a shift ended this step (in its target gear)
  bool shift_timed_out;                ///< a state timeout of the gear-shift state machine fired
  bool ems_timeout;                    ///< EMS_Engine or EMS_Pedal timed out
  bool esc_timeout;
  bool scu_timeout;
  bool can_frame_rejected;     ///< some frame failed E2E or range this step
  bool can_frame_accepted;     ///< some frame passed this step
  bool step_overrun;           ///< the previous step exceeded its 1 ms slot
  bool sensor_value_replaced;  ///< input conditioning replaced a non-finite value this step
};

/// Fills the CAN fields of inputs from the receiver state.
void diagnostic_monitor_can_inputs(const CanRxState& rx, DiagnosticMonitorInputs& inputs);

struct DiagnosticMonitorState {
  float last_position_mm[kPositionSensorCount];
  bool have_last_position;
  bool pressure_low;  ///< latched between accumulator_min_bar and accumulator_recover_bar
};

struct DiagnosticMonitorOutput {
  DemReport report[kDemEventCount];
  bool pressure_permits_shift;  ///< immediate, not debounced: no shift below the threshold
};

void diagnostic_monitors_init(DiagnosticMonitorState& state);

DiagnosticMonitorOutput diagnostic_monitors_step(DiagnosticMonitorState& state, const DiagnosticMonitorParams& params,
                                                 const DiagnosticMonitorInputs& inputs);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_DIAGNOSTIC_MONITORS_HPP
