#include "amtcal/tcu/tcu.hpp"

#include "amtcal/tcu/asmc.hpp"
#include "amtcal/tcu/gate_selection.hpp"
#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/scalar.hpp"
#include "amtcal/tcu/sync_speed_difference.hpp"

namespace amtcal {
namespace tcu {

static_assert(kTcuMaxTxFramesPerStep == kCanTxMessageCount, "TcuOutputs must hold every frame can_tx sends");

void tcu_init(TcuState& state) {
  state = TcuState{};
  state.step_count = 0U;
  input_conditioning_init(state.inputs);
  state.conditioned = state.inputs.last_good;
  shift_management_init(state.shift_management);
  gear_shift_init(state.gear_shift, Gear::Neutral);
  launch_init(state.launch);
  actuator_control_init(state.actuator);
  state.shift_kind = ShiftKind::None;
  state.trajectory_ms = TrajectoryDurations{0.0F, 0.0F, 0.0F};  // set when a sleeve trajectory starts
  state.trajectory_from_map = false;
}

namespace {

void tick(uint16_t& ms) {
  if (ms < 0xFFFFU) {
    ++ms;
  }
}

/// Gate the switch valves select (Table 2.1 / plant gate_selection): off/off 1/2, on/on 3/4,
/// off/on 5, on/off R.
GateId gate_of_valves(bool sv1_on, bool sv2_on) {
  if (sv1_on) {
    return sv2_on ? GateId::G34 : GateId::GR;
  }
  return sv2_on ? GateId::G5 : GateId::G12;
}

/// End position of a gear in the sensor frame: PCV1 pushes towards +, 2nd/4th; PCV2 towards -.
float end_position_mm(const ActuatorCalibration& cal, Gear g) {
  const bool pcv1 = gate_valves(g).pushing_valve == ShiftValve::Pcv1;
  const float towards_plus = (pcv1 == cal.pcv1_increases_position) ? 1.0F : -1.0F;
  return cal.trajectory.neutral_mm + (towards_plus * cal.trajectory.end_offset_mm);
}

ShiftFeedback shift_feedback(const TcuState& state, const TcuCalibration& cal, const SensorInputs& s,
                             const CanInputs& can) {
  const ShiftFeedbackParams& p = cal.feedback;
  const ShiftActuatorCommand& cmd = state.gear_shift.command;
  ShiftFeedback f{};
  // Torque: the engine ECU reports the torque following the request; without a valid
  // engine message the calibrated response delay stands in for it.
  f.torque_reduced = cmd.torque_intervention_active &&
                     (can.engine_message_valid
                          ? (can.engine_torque_Nm <= (cmd.engine_torque_request_Nm + p.torque_reduced_tolerance_Nm))
                          : (state.ms_torque_requested >= p.torque_reduction_delay_ms));
  f.clutch_open = s.clutch_position_mm >= (cal.gear_shift.clutch_open_mm - p.clutch_open_tolerance_mm);
  f.clutch_closed = s.clutch_position_mm <= p.clutch_closed_tolerance_mm;
  f.speeds_synchronized = abs_f(s.engine_speed_rpm - s.input_shaft_speed_rpm) < p.sync_speed_threshold_rpm;
  f.sleeve_in_neutral = abs_f(s.gear_position_mm - cal.actuator.trajectory.neutral_mm) <= p.sleeve_neutral_tolerance_mm;
  const GateId gate = gate_of_valves(cmd.sv1_on, cmd.sv2_on);
  f.gate_selected = abs_f(s.gate_position_mm - p.gate_position_mm[static_cast<uint32_t>(gate)]) <= p.gate_tolerance_mm;
  f.sleeve_engaged = (cmd.sleeve_target_gear != Gear::Neutral) &&
                     (abs_f(s.gear_position_mm - end_position_mm(cal.actuator, cmd.sleeve_target_gear)) <=
                      p.sleeve_engaged_tolerance_mm);
  return f;
}

constexpr bool is_launch_gear(Gear g) { return (g == Gear::First) || (g == Gear::Reverse); }

/// The launch unit may command the clutch: a launch gear engaged with the machine idle or
/// handing the torque back, or being re-engaged (ClutchClose) into a launch gear.
bool launch_owns_clutch(ShiftState s, Gear engaged, Gear shift_target) {
  const bool gear = is_launch_gear(engaged) || ((s == ShiftState::ClutchClose) && is_launch_gear(shift_target));
  return gear && ((s == ShiftState::Idle) || (s == ShiftState::ClutchClose) || (s == ShiftState::TorqueUp));
}

/// Latches the operating point when a shift starts and looks up its (t1, t2, t3) when the
/// sleeve trajectory starts (gear pair, shift kind, mode, shift speed = n1 at shift start).
void shift_durations(TcuState& state, const TcuCalibration& cal, const GearShiftOutput& gs,
                     const ShiftManagementOutputs& sm) {
  if (gs.action == ShiftAction::StartShift) {
    state.shift_kind = sm.strategy.kind;
    state.shift_speed_rpm = state.conditioned.input_shaft_speed_rpm;
    state.shift_torque_Nm = sm.can.engine_message_valid ? sm.can.engine_torque_Nm : 0.0F;
  }
  if (gs.command.sleeve_trajectory_start) {
    state.trajectory_ms = shift_trajectory_durations(
        cal.trajectory_maps, cal.actuator.trajectory, state.gear_shift.source_gear, gs.shift_target_gear,
        state.shift_kind, sm.driver.mode, state.shift_speed_rpm, state.shift_torque_Nm, state.trajectory_from_map);
  }
}

/// The synchronizer and clutch command of this step from the state machine (and launch).
/// Sleeve: Shift while synchronizing (the mode changes from Hold, so the actuator starts
/// the trajectory), Hold at neutral while the sleeve is taken out / the gate changes and in
/// Failsafe, Off otherwise: an engaged gear is held by the detent, not by the valves.
ActuatorCommand actuator_command(TcuState& state, const TcuCalibration& cal, const GearShiftOutput& gs,
                                 const ShiftManagementOutputs& sm) {
  const float neutral_mm = cal.actuator.trajectory.neutral_mm;
  ActuatorCommand c{SyncMode::Off,        gs.command.sleeve_target_gear, neutral_mm,
                    ClutchMode::Position, gs.command.clutch_target_mm,   0.0F,
                    state.trajectory_ms};
  switch (gs.state) {
    case ShiftState::Synchronize:
      c.sync_mode = SyncMode::Shift;
      break;
    case ShiftState::SleeveToNeutral:
    case ShiftState::GateSelect:
      c.sync_mode = SyncMode::Hold;
      break;
    case ShiftState::Failsafe:
      c.sync_mode = sm.reaction.shift_actuator_usable ? SyncMode::Hold : SyncMode::Off;
      break;
    case ShiftState::Idle:
    case ShiftState::TorqueDown:
    case ShiftState::ClutchOpen:
    case ShiftState::ClutchClose:
    case ShiftState::TorqueUp:
    default:
      c.sync_mode = SyncMode::Off;
      break;
  }
  if (gs.action == ShiftAction::CloseClutch || gs.action == ShiftAction::AbortKeepGear) {
    state.reengage_slip_start_rpm =
        finite_or(state.conditioned.engine_speed_rpm - state.conditioned.input_shaft_speed_rpm, 0.0F);
  }
  if (gs.command.clutch_slip_control) {
    // Re-engagement slip profile: the slip target and the kiss-point feedforward ramp to
    // zero over reengage_slip_ramp_ms; then the clutch is closed.
    const float fraction =
        (cal.reengage_slip_ramp_ms > 0U)
            ? clamp(static_cast<float>(gs.state == ShiftState::ClutchClose ? state.gear_shift.ms_in_state : 0U) /
                        static_cast<float>(cal.reengage_slip_ramp_ms),
                    0.0F, 1.0F)
            : 1.0F;
    c.clutch_mode = (fraction < 1.0F) ? ClutchMode::Slip : ClutchMode::Position;  // ramp done: closed
    c.clutch_target_mm = cal.launch.kiss_point_mm * (1.0F - fraction);
    c.clutch_slip_target_rpm = state.reengage_slip_start_rpm * (1.0F - fraction);
  }
  if (state.launch_out.active) {
    c.clutch_mode = state.launch_out.clutch_mode;
    c.clutch_target_mm = state.launch_out.clutch_target_mm;
    c.clutch_slip_target_rpm = state.launch_out.clutch_slip_target_rpm;
  }
  if (sm.reaction.open_clutch) {
    c.clutch_mode = ClutchMode::Position;
    c.clutch_target_mm = cal.gear_shift.clutch_open_mm;
  }
  return c;
}

}  // namespace

TcuOutputs tcu_step(TcuState& state, const TcuCalibration& cal, const TcuInputs& inputs) {
  if (state.step_count < 0xFFFFFFFFU) {
    ++state.step_count;
  }
  // 1. Input conditioning: no NaN/inf reaches a controller.
  const uint32_t replaced_before = state.inputs.invalid_total;
  state.conditioned = input_conditioning_step(state.inputs, inputs.sensors);
  const SensorInputs& s = state.conditioned;

  // 2.-3. Shift management: CAN rx/E2E, monitors, DEM, fault reaction, strategy, CAN tx.
  // It sees the state machine's status of the previous step (the machine runs after it).
  const GearShiftOutput& prev = state.gear_shift_out;
  ShiftManagementInputs smi{};
  smi.rx_frames = &inputs.rx_frames[0];
  smi.rx_frame_count =
      (inputs.rx_frame_count < kTcuMaxRxFramesPerStep) ? inputs.rx_frame_count : kTcuMaxRxFramesPerStep;
  smi.sensors = s;
  smi.sensor_value_replaced = state.inputs.invalid_total != replaced_before;
  smi.hardwired_driver = inputs.driver;
  smi.engaged_gear = state.gear_shift.engaged_gear;
  smi.shift_active = prev.shift_active;
  smi.shift_elapsed_ms = prev.shift_elapsed_ms;
  smi.shift_finished = prev.shift_finished;
  smi.shift_timed_out = prev.shift_timed_out;
  smi.shift_state = static_cast<uint8_t>(state.gear_shift.state);
  for (uint32_t k = 0U; k < kValveCount; ++k) {
    smi.valve_command_A[k] = state.valve_command_A[k];
  }
  smi.engine_torque_request_Nm = state.engine_torque_request_Nm;
  smi.torque_intervention_active = state.torque_intervention_active;
  smi.step_overrun = inputs.step_overrun;
  ShiftManagementOutputs& sm = state.shift_management_out;
  shift_management_step(state.shift_management, cal.shift_management, smi, sm);

  // 4. Gear-shift state machine on feedback from the conditioned sensors.
  GearShiftInputs gsi{};
  gsi.target_gear = sm.strategy.target_gear;
  gsi.shift_permitted = sm.reaction.shift_actuator_usable && sm.pressure_permits_shift;
  gsi.feedback = shift_feedback(state, cal, s, sm.can);
  gsi.trajectory_total_ms = state.trajectory_ms.t1_ms + state.trajectory_ms.t2_ms + state.trajectory_ms.t3_ms;
  // Launch gears at standstill: the launch unit takes the clutch over from the machine's
  // re-engagement, so "closed and synchronized" is its business (it may stay open on the brake).
  const bool clutch_with_launch =
      launch_owns_clutch(state.gear_shift.state, state.gear_shift.engaged_gear, state.gear_shift.shift_target_gear);
  if (clutch_with_launch && (state.launch.phase != LaunchPhase::Inactive)) {
    gsi.feedback.clutch_closed = true;
    gsi.feedback.speeds_synchronized = true;
  }
  state.gear_shift_out = gear_shift_step(state.gear_shift, cal.gear_shift, gsi);
  const GearShiftOutput& gs = state.gear_shift_out;
  if (gs.command.torque_intervention_active) {
    tick(state.ms_torque_requested);
  } else {
    state.ms_torque_requested = 0U;
  }

  // 5. Launch and creep.
  const bool launch_enabled = launch_owns_clutch(gs.state, gs.engaged_gear, gs.shift_target_gear);
  const LaunchInputs li{launch_enabled,
                        sm.vehicle_speed_kmh,
                        sm.can.pedal_message_valid ? sm.can.accelerator_pedal_pct : 0.0F,
                        sm.can.brake_message_valid ? sm.can.brake_pressed : true,
                        s.engine_speed_rpm,
                        s.input_shaft_speed_rpm};
  state.launch_out = launch_step(state.launch, cal.launch, li);

  // 6. Actuator command with the shift's trajectory durations, then actuator control.
  shift_durations(state, cal, gs, sm);
  state.actuator_command = actuator_command(state, cal, gs, sm);
  const ActuatorMeasurements meas{
      s.gear_position_mm,
      s.clutch_position_mm,
      sync_speed_difference_rad_s(gs.command.sleeve_target_gear, s.input_shaft_speed_rpm, s.output_shaft_speed_rpm),
      s.engine_speed_rpm - s.input_shaft_speed_rpm,
      s.pcv1_current_A,
      s.pcv2_current_A,
      s.clutch_valve_current_A,
      s.battery_voltage_V};
  const ActuatorControlOutput act = actuator_control_step(state.actuator, cal.actuator, state.actuator_command, meas);

  // 7. Output checks: every value finite and in range; the status for the next step.
  TcuOutputs out = safe_outputs();
  out.pcv1_duty = clamp(finite_or(act.pcv1_duty, 0.0F), -1.0F, 1.0F);
  out.pcv2_duty = clamp(finite_or(act.pcv2_duty, 0.0F), -1.0F, 1.0F);
  out.clutch_valve_duty = clamp(finite_or(act.clutch_valve_duty, 0.0F), -1.0F, 1.0F);
  const float max_pcv_A = cal.actuator.pcv_current.current_limit_A;
  const float max_clutch_A = cal.actuator.clutch_current.current_limit_A;
  out.pcv1_current_target_A = clamp(finite_or(act.pcv1_current_target_A, 0.0F), 0.0F, max_pcv_A);
  out.pcv2_current_target_A = clamp(finite_or(act.pcv2_current_target_A, 0.0F), 0.0F, max_pcv_A);
  out.clutch_valve_current_target_A = clamp(finite_or(act.clutch_valve_current_target_A, 0.0F), 0.0F, max_clutch_A);
  out.sv1_on = gs.command.sv1_on;
  out.sv2_on = gs.command.sv2_on;
  out.engine_torque_request_Nm = clamp(finite_or(gs.command.engine_torque_request_Nm, cal.gear_shift.max_torque_Nm),
                                       0.0F, cal.gear_shift.max_torque_Nm);
  out.torque_intervention_active = gs.command.torque_intervention_active;
  out.clutch_target_mm =
      clamp(finite_or(state.actuator_command.clutch_target_mm, 0.0F), 0.0F, cal.actuator.clutch.max_travel_mm);
  out.current_gear = gs.engaged_gear;
  out.target_gear = sm.strategy.target_gear;
  out.shift_state = static_cast<uint8_t>(gs.state);
  out.active_dtc_count = dem_confirmed_dtc_count(state.shift_management.dem);
  out.fault_reaction_level = static_cast<uint8_t>(sm.reaction.effective);
  out.warning_lamp = sm.reaction.warning_lamp;
  const DemDtcRecord latest = dem_latest_confirmed_dtc(state.shift_management.dem, cal.shift_management.dem);
  out.latest_confirmed_dtc = latest.dtc;
  out.latest_confirmed_dtc_status = latest.status;
  out.tx_frame_count = (sm.tx_frame_count < kTcuMaxTxFramesPerStep) ? sm.tx_frame_count : kTcuMaxTxFramesPerStep;
  for (uint32_t i = 0U; i < kTcuMaxTxFramesPerStep; ++i) {
    out.tx_frames[i] = sm.tx_frames[i];
  }
  state.valve_command_A[0] = out.pcv1_current_target_A;
  state.valve_command_A[1] = out.pcv2_current_target_A;
  state.valve_command_A[2] = out.clutch_valve_current_target_A;
  state.engine_torque_request_Nm = out.engine_torque_request_Nm;
  state.torque_intervention_active = out.torque_intervention_active;
  return out;
}

}  // namespace tcu
}  // namespace amtcal
