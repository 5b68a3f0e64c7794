// The shift-management basic and strategy functions of one TCU step, composed in their
// order (docs/ARCHITECTURE.md "Inside the TCU step", items 2-3): CAN reception with E2E and
// timeouts -> fault monitors -> diagnostic event manager -> fault reaction -> shift strategy
// -> CAN transmission. The gear-shift state machine and the actuator controllers are not
// part of it: their state (engaged gear, shift running, valve commands) comes in as inputs.
#ifndef AMTCAL_TCU_SHIFT_MANAGEMENT_HPP
#define AMTCAL_TCU_SHIFT_MANAGEMENT_HPP

#include <cstdint>

#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/can_tx.hpp"
#include "amtcal/tcu/dem.hpp"
#include "amtcal/tcu/diagnostic_monitors.hpp"
#include "amtcal/tcu/fault_reaction.hpp"
#include "amtcal/tcu/shift_strategy.hpp"
#include "amtcal/tcu/tcu_io.hpp"

// struct ShiftManagementParams (strategy, monitors, DEM, fault reaction), generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/shift_management_params_struct.hpp"

namespace amtcal {
namespace tcu {

constexpr ShiftManagementParams default_shift_management_params() {
  ShiftManagementParams p{};
  p.strategy = default_shift_strategy_params();
  p.monitors = default_diagnostic_monitor_params();
  p.dem = default_dem_params();
  p.reaction = default_fault_reaction_params();
  return p;
}

struct ShiftManagementInputs {
  const CanFrame* rx_frames;  ///< frames received since the last step (may be null)
  uint32_t rx_frame_count;
  SensorInputs sensors;           ///< after input conditioning
  bool sensor_value_replaced;     ///< input conditioning replaced a value this step
  DriverInputs hardwired_driver;  ///< used when SCU_Driver is not valid
  Gear engaged_gear;              ///< from the gear-shift state machine
  bool shift_active;
  uint16_t shift_elapsed_ms;
  bool shift_finished;
  bool shift_timed_out;                ///< GearShiftOutput::shift_timed_out
  uint8_t shift_state;                 ///< state id for TCU_Status
  float valve_command_A[kValveCount];  ///< previous step's current set points
  float engine_torque_request_Nm;      ///< for TCU_Status
  bool torque_intervention_active;
  bool step_overrun;  ///< from the scheduler
};

struct ShiftManagementOutputs {
  ShiftStrategyOutput strategy;  ///< target gear after the fault reaction's override
  FaultReactionOutput reaction;
  CanInputs can;        ///< decoded bus signals with valid flags
  DriverInputs driver;  ///< the driver inputs the strategy used
  float vehicle_speed_kmh;
  bool pressure_permits_shift;
  uint32_t tx_frame_count;
  CanFrame tx_frames[kCanTxMessageCount];
};

struct ShiftManagementState {
  uint32_t time_ms;
  CanRxState rx;
  CanTxState tx;
  DiagnosticMonitorState monitors;
  DemState dem;
  FaultReactionState reaction;
  ShiftStrategyState strategy;
};

void shift_management_init(ShiftManagementState& state);

void shift_management_step(ShiftManagementState& state, const ShiftManagementParams& params,
                           const ShiftManagementInputs& inputs, ShiftManagementOutputs& outputs);

/// Ignition cycle: DEM operation cycle and reaction escalation start over.
void shift_management_restart_operation_cycle(ShiftManagementState& state, const ShiftManagementParams& params);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SHIFT_MANAGEMENT_HPP
