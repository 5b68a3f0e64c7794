#include "amtcal/tcu/shift_management.hpp"

#include "amtcal/tcu/gear_ratios.hpp"

namespace amtcal {
namespace tcu {

void shift_management_init(ShiftManagementState& state) {
  state.time_ms = 0U;
  can_rx_init(state.rx);
  can_tx_init(state.tx);
  diagnostic_monitors_init(state.monitors);
  dem_init(state.dem);
  fault_reaction_init(state.reaction);
  shift_strategy_init(state.strategy);
}

void shift_management_restart_operation_cycle(ShiftManagementState& state, const ShiftManagementParams& params) {
  dem_restart_operation_cycle(state.dem, params.dem);
  fault_reaction_restart_operation_cycle(state.reaction);
}

void shift_management_step(ShiftManagementState& state, const ShiftManagementParams& params,
                           const ShiftManagementInputs& inputs, ShiftManagementOutputs& outputs) {
  if (state.time_ms < 0xFFFFFFFFU) {
    ++state.time_ms;
  }
  // 1. CAN reception.
  can_rx_step(state.rx, inputs.rx_frames, inputs.rx_frame_count);
  outputs.can = state.rx.can;
  outputs.driver = state.rx.driver_message_valid ? state.rx.driver : inputs.hardwired_driver;
  const float v_kmh = vehicle_speed_kmh_from_output_rpm(inputs.sensors.output_shaft_speed_rpm);
  outputs.vehicle_speed_kmh = v_kmh;

  // 2. Monitors -> event manager, with this step's environment as the freeze frame.
  DiagnosticMonitorInputs mon{};
  mon.sensors = inputs.sensors;
  for (uint32_t k = 0U; k < kValveCount; ++k) {
    mon.valve_command_A[k] = inputs.valve_command_A[k];
  }
  mon.engaged_gear = inputs.engaged_gear;
  mon.shift_active = inputs.shift_active;
  mon.shift_elapsed_ms = inputs.shift_elapsed_ms;
  mon.shift_finished = inputs.shift_finished;
  mon.shift_timed_out = inputs.shift_timed_out;
  mon.step_overrun = inputs.step_overrun;
  mon.sensor_value_replaced = inputs.sensor_value_replaced;
  diagnostic_monitor_can_inputs(state.rx, mon);
  const DiagnosticMonitorOutput reports = diagnostic_monitors_step(state.monitors, params.monitors, mon);
  outputs.pressure_permits_shift = reports.pressure_permits_shift;
  const DemFreezeFrame environment{state.time_ms,
                                   inputs.sensors.engine_speed_rpm,
                                   inputs.sensors.input_shaft_speed_rpm,
                                   inputs.sensors.output_shaft_speed_rpm,
                                   v_kmh,
                                   inputs.sensors.accumulator_pressure_bar,
                                   inputs.sensors.gear_position_mm,
                                   inputs.engaged_gear,
                                   state.strategy.target_gear,
                                   false};
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    dem_report(state.dem, params.dem, static_cast<DemEvent>(i), reports.report[i], environment);
  }

  // 3. Fault reaction, then the strategy under its constraints.
  outputs.reaction = fault_reaction_step(state.reaction, params.reaction, state.dem, v_kmh, inputs.engaged_gear);
  const ShiftStrategyInputs strategy_in{v_kmh,
                                        state.rx.can.pedal_message_valid ? state.rx.can.accelerator_pedal_pct : 0.0F,
                                        state.rx.can.engine_torque_Nm,
                                        state.rx.can.engine_message_valid,
                                        outputs.driver.lever,
                                        outputs.driver.mode,
                                        outputs.driver.tip_up,
                                        outputs.driver.tip_down,
                                        inputs.engaged_gear,
                                        inputs.shift_active,
                                        outputs.reaction.shift_permitted && reports.pressure_permits_shift};
  outputs.strategy = shift_strategy_step(state.strategy, params.strategy, strategy_in);
  if (!outputs.reaction.shift_actuator_usable) {
    outputs.strategy.target_gear = inputs.engaged_gear;  // nothing can move the sleeve
  } else if (outputs.reaction.force_gear && !inputs.shift_active) {
    outputs.strategy.target_gear = outputs.reaction.forced_gear;
  } else {
    // the strategy's choice stands
  }
  state.strategy.target_gear = outputs.strategy.target_gear;
  outputs.strategy.kind = shift_kind_of(inputs.engaged_gear, outputs.strategy.target_gear,
                                        shift_strategy_is_power(params.strategy, strategy_in));

  // 4. CAN transmission.
  const DemDtcRecord latest = dem_latest_confirmed_dtc(state.dem, params.dem);
  const CanTxSignals tx{inputs.engaged_gear,
                        outputs.strategy.target_gear,
                        inputs.shift_state,
                        inputs.engine_torque_request_Nm,
                        inputs.torque_intervention_active,
                        dem_confirmed_dtc_count(state.dem),
                        static_cast<uint8_t>(outputs.reaction.effective),
                        outputs.reaction.warning_lamp,
                        latest.dtc,
                        latest.status};
  outputs.tx_frame_count = can_tx_step(state.tx, tx, outputs.tx_frames);
}

}  // namespace tcu
}  // namespace amtcal
