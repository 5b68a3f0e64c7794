// Gear-shift state machine for N, 1-5 and R (thesis §2.1, Fig. 2.33; SPEC §4.3): engine
// torque intervention down, clutch open, sleeve out of the old gear to neutral, gate
// selection with SV1/SV2 (Table 2.1, gate_selection.hpp), synchronization along the
// (t1, t2, t3) trajectory, clutch re-engagement (the clutch controller applies the slip
// profile), torque hand-back. The whole behaviour is the constexpr table kShiftTransitions
// in gear_shift_state_machine.cpp (drawn in docs/DIAGNOSTICS.md, "Gear-shift state machine"); this unit only evaluates
// events and applies actions.
//
// The machine drives a narrow actuator command (ShiftActuatorCommand) and reads narrow
// feedback (ShiftFeedback); the actuator controllers and sensors fill the feedback.
#ifndef AMTCAL_TCU_GEAR_SHIFT_STATE_MACHINE_HPP
#define AMTCAL_TCU_GEAR_SHIFT_STATE_MACHINE_HPP

#include <cstdint>

#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

enum class ShiftState : uint8_t {
  Idle = 0U,             ///< a gear (or neutral) engaged, clutch closed, no intervention
  TorqueDown = 1U,       ///< engine torque requested down
  ClutchOpen = 2U,       ///< clutch opening
  SleeveToNeutral = 3U,  ///< sleeve leaving the old gear
  GateSelect = 4U,       ///< SV1/SV2 set for the target gear's gate
  Synchronize = 5U,      ///< sleeve on the (t1, t2, t3) trajectory into the target gear
  ClutchClose = 6U,      ///< clutch re-engaging with slip control
  TorqueUp = 7U,         ///< torque limit ramped back to the driver's demand
  Failsafe = 8U,         ///< clutch open, no intervention, sleeve to neutral, valves off; left only by a new request
};
constexpr uint32_t kShiftStateCount = 9U;

enum class ShiftEvent : uint8_t {
  ShiftRequested,  ///< Idle/Failsafe: target differs from the engaged gear and shifting is permitted
  TorqueReduced,   ///< engine follows the torque request
  ClutchOpened,
  SleeveInNeutral,
  TargetIsNeutral,  ///< guard: nothing to engage
  GateSelected,
  SleeveEngaged,        ///< sleeve at the end position of the target gear
  ClutchClosedSynced,   ///< clutch closed and engine speed = input shaft speed
  TorqueRampDone,       ///< torque_ramp_ms elapsed in TorqueUp
  TimeoutNoGearToKeep,  ///< Timeout while no gear is engaged any more (the sleeve left its gear)
  Timeout,              ///< time in the state exceeded the row's timeout
};

enum class ShiftAction : uint8_t {
  None,
  StartShift,  ///< store source/target, request torque down
  OpenClutch,
  SleeveToNeutral,
  SelectGate,
  StartSynchronization,  ///< sleeve target = target gear, trajectory start
  CloseClutch,
  RampTorqueUp,
  FinishShift,    ///< engaged gear = target; intervention off
  HandleTimeout,  ///< bounded retry -> previous gear -> neutral (failsafe)
  AbortKeepGear,  ///< give up before the sleeve left the gear: close the clutch again
  EnterFailsafe,
};

/// One row: in `state`, when `event` holds, do `action` and go to `next`. For Timeout rows
/// timeout_ms is the time allowed in `state`, or kTimeoutFollowsTrajectory. Rows of a state are
/// tried in table order.
/// Timeout of a state that runs the sleeve trajectory: the running shift's t1 + t2 + t3 plus
/// GearShiftParams::synchronize_margin_ms, so every allowed trajectory fits.
constexpr uint16_t kTimeoutFollowsTrajectory = 0xFFFFU;

struct ShiftTransition {
  ShiftState state;
  ShiftEvent event;
  ShiftAction action;
  ShiftState next;
  uint16_t timeout_ms;
};

constexpr uint32_t kShiftTransitionCount = 17U;
using ShiftTransitionTable = ShiftTransition[kShiftTransitionCount];

/// The table (defined in gear_shift_state_machine.cpp, in flash).
const ShiftTransitionTable& shift_transition_table();

struct ShiftActuatorCommand {
  float engine_torque_request_Nm;  ///< torque limit sent to the engine ECU
  bool torque_intervention_active;
  float clutch_target_mm;        ///< release travel: 0 closed, clutch_open_mm open
  bool clutch_slip_control;      ///< re-engagement: the clutch controller follows its slip profile
  Gear sleeve_target_gear;       ///< Neutral = neutral position
  bool sleeve_trajectory_start;  ///< true in the one step the (t1, t2, t3) trajectory starts
  bool sv1_on;                   ///< gate selection, Table 2.1: the target gear's gate from
  bool sv2_on;                   ///< GateSelect on, the engaged gear's gate otherwise
};

struct ShiftFeedback {
  bool torque_reduced;
  bool clutch_open;
  bool clutch_closed;
  bool speeds_synchronized;
  bool sleeve_in_neutral;
  bool gate_selected;   ///< gate cylinder at the gate the switch valves select
  bool sleeve_engaged;  ///< sleeve at the end position of sleeve_target_gear
};

}  // namespace tcu
}  // namespace amtcal

// struct GearShiftParams and constexpr default_gear_shift_params(), generated from
// tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/gear_shift_defaults.hpp"
#include "amtcal/tcu/schema/gear_shift_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct GearShiftInputs {
  Gear target_gear;  ///< from the strategy / fault reaction
  bool shift_permitted;
  ShiftFeedback feedback;
  float trajectory_total_ms;  ///< t1 + t2 + t3 of the running shift's sleeve trajectory
};

struct GearShiftState {
  ShiftState state;
  Gear engaged_gear;
  Gear source_gear;        ///< gear the running shift started from
  Gear shift_target_gear;  ///< gear the running shift goes to
  uint16_t ms_in_state;
  uint16_t ms_in_shift;
  uint8_t retries;  ///< timeouts handled in the running shift
  ShiftActuatorCommand command;
};

struct GearShiftOutput {
  ShiftActuatorCommand command;
  ShiftState state;
  Gear engaged_gear;
  Gear shift_target_gear;
  bool shift_active;
  uint16_t shift_elapsed_ms;
  bool shift_finished;   ///< this step, in the target gear
  bool shift_timed_out;  ///< a state timeout fired this step
  ShiftAction action;    ///< the action taken this step (telemetry, tests)
};

/// Starts in Idle with `engaged` (Neutral after power-up), clutch closed, valves off.
void gear_shift_init(GearShiftState& state, Gear engaged);

GearShiftOutput gear_shift_step(GearShiftState& state, const GearShiftParams& params, const GearShiftInputs& inputs);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_GEAR_SHIFT_STATE_MACHINE_HPP
