#include "amtcal/tcu/gear_shift_state_machine.hpp"

#include "amtcal/tcu/gate_selection.hpp"
#include "amtcal/tcu/lookup_table.hpp"
#include "amtcal/tcu/position_trajectory.hpp"
#include "amtcal/tcu/scalar.hpp"
#include "amtcal/tcu/schema/shift_timeouts_defaults.hpp"

namespace amtcal {
namespace tcu {

namespace {
using S = ShiftState;
using E = ShiftEvent;
using A = ShiftAction;

// The whole gear-shift behaviour. The state timeouts are declared in tcu/calibration/schema.toml
// (block shift_timeouts, with the reasons for their values).
// clang-format off
constexpr ShiftTransition kShiftTransitions[kShiftTransitionCount] = {
    // state               event                   action                    next                timeout_ms
    {S::Idle,            E::ShiftRequested,     A::StartShift,           S::TorqueDown,        0U},
    {S::TorqueDown,      E::TorqueReduced,      A::OpenClutch,           S::ClutchOpen,        0U},
    {S::TorqueDown,      E::Timeout,            A::AbortKeepGear,        S::ClutchClose,     kTorqueDownTimeout_ms},
    {S::ClutchOpen,      E::ClutchOpened,       A::SleeveToNeutral,      S::SleeveToNeutral,   0U},
    {S::ClutchOpen,      E::Timeout,            A::AbortKeepGear,        S::ClutchClose,     kClutchOpenTimeout_ms},
    {S::SleeveToNeutral, E::TargetIsNeutral,    A::CloseClutch,          S::ClutchClose,       0U},
    {S::SleeveToNeutral, E::SleeveInNeutral,    A::SelectGate,           S::GateSelect,        0U},
    {S::SleeveToNeutral, E::TimeoutNoGearToKeep, A::EnterFailsafe,      S::Failsafe,       kSleeveToNeutralTimeout_ms},
    {S::SleeveToNeutral, E::Timeout,            A::AbortKeepGear,        S::ClutchClose,    kSleeveToNeutralTimeout_ms},
    {S::GateSelect,      E::GateSelected,       A::StartSynchronization, S::Synchronize,       0U},
    {S::GateSelect,      E::Timeout,            A::HandleTimeout,        S::SleeveToNeutral, kGateSelectTimeout_ms},
    {S::Synchronize,     E::SleeveEngaged,      A::CloseClutch,          S::ClutchClose,       0U},
    {S::Synchronize,     E::Timeout,            A::HandleTimeout,        S::SleeveToNeutral, kTimeoutFollowsTrajectory},
    {S::ClutchClose,     E::ClutchClosedSynced, A::RampTorqueUp,         S::TorqueUp,          0U},
    {S::ClutchClose,     E::Timeout,            A::RampTorqueUp,         S::TorqueUp,        kClutchCloseTimeout_ms},
    {S::TorqueUp,        E::TorqueRampDone,     A::FinishShift,          S::Idle,              0U},
    {S::Failsafe,        E::ShiftRequested,     A::StartShift,           S::TorqueDown,        0U},
};
// clang-format on

}  // namespace

const ShiftTransitionTable& shift_transition_table() { return kShiftTransitions; }

namespace {

constexpr uint16_t kMsMax = 0xFFFFU;

void tick(uint16_t& ms) {
  if (ms < kMsMax) {
    ++ms;
  }
}

/// The time a row allows in its state (ms).
uint32_t allowed_ms(const ShiftTransition& row, const GearShiftParams& p, const GearShiftInputs& in) {
  if (row.timeout_ms != kTimeoutFollowsTrajectory) {
    return static_cast<uint32_t>(row.timeout_ms);
  }
  constexpr float kLongestTrajectory_ms = 3.0F * kTrajectoryMaxDuration_ms;
  const float total_ms = clamp(finite_or(in.trajectory_total_ms, kLongestTrajectory_ms), 0.0F, kLongestTrajectory_ms);
  uint32_t whole_ms = static_cast<uint32_t>(total_ms);
  if (static_cast<float>(whole_ms) < total_ms) {
    ++whole_ms;  // the trajectory's last, partial millisecond
  }
  return whole_ms + static_cast<uint32_t>(p.synchronize_margin_ms);
}

bool event_holds(E event, const ShiftTransition& row, const GearShiftState& s, const GearShiftParams& p,
                 const GearShiftInputs& in) {
  const ShiftFeedback& f = in.feedback;
  const bool timed_out = static_cast<uint32_t>(s.ms_in_state) > allowed_ms(row, p, in);
  switch (event) {
    case E::ShiftRequested:
      return in.shift_permitted && ((in.target_gear != s.engaged_gear) || (s.state == S::Failsafe));
    case E::TorqueReduced:
      return f.torque_reduced;
    case E::ClutchOpened:
      return f.clutch_open;
    case E::SleeveInNeutral:
      return f.sleeve_in_neutral;
    case E::TargetIsNeutral:
      return f.sleeve_in_neutral && (s.shift_target_gear == Gear::Neutral);
    case E::GateSelected:
      return f.gate_selected;
    case E::SleeveEngaged:
      return f.sleeve_engaged;
    case E::ClutchClosedSynced:
      return f.clutch_closed && f.speeds_synchronized;
    case E::TorqueRampDone:
      return s.ms_in_state >= p.torque_ramp_ms;
    case E::TimeoutNoGearToKeep:
      return timed_out && (s.engaged_gear == Gear::Neutral);
    case E::Timeout:
    default:
      return timed_out;
  }
}

void valves_off(ShiftActuatorCommand& c) {
  c.sv1_on = false;
  c.sv2_on = false;
}

void apply(A action, GearShiftState& s, const GearShiftParams& p, const GearShiftInputs& in) {
  ShiftActuatorCommand& c = s.command;
  switch (action) {
    case A::StartShift:
      s.source_gear = s.engaged_gear;
      s.shift_target_gear = in.target_gear;
      s.retries = 0U;
      s.ms_in_shift = 0U;
      c.torque_intervention_active = true;
      c.engine_torque_request_Nm = p.intervention_torque_Nm;
      break;
    case A::OpenClutch:
      c.clutch_target_mm = p.clutch_open_mm;
      c.clutch_slip_control = false;
      break;
    case A::SleeveToNeutral:
      c.sleeve_target_gear = Gear::Neutral;
      break;
    case A::SelectGate: {
      const GateValves v = gate_valves(s.shift_target_gear);
      c.sv1_on = v.sv1_on;
      c.sv2_on = v.sv2_on;
      break;
    }
    case A::StartSynchronization:
      c.sleeve_target_gear = s.shift_target_gear;
      c.sleeve_trajectory_start = true;
      break;
    case A::CloseClutch: {
      c.clutch_target_mm = 0.0F;
      c.clutch_slip_control = true;
      // Switch valves stay as Table 2.1 gives them for the gear now engaged.
      const GateValves v = gate_valves(s.shift_target_gear);
      c.sv1_on = v.sv1_on;
      c.sv2_on = v.sv2_on;
      break;
    }
    case A::RampTorqueUp:
      c.clutch_slip_control = false;
      break;
    case A::FinishShift:
      c.torque_intervention_active = false;
      c.engine_torque_request_Nm = p.max_torque_Nm;
      break;
    case A::HandleTimeout:
      // Escalation within one shift: bounded retry, then the gear it came from, then neutral.
      if (s.retries < 0xFFU) {
        ++s.retries;
      }
      if (s.retries > p.max_retries) {
        const bool back_possible = (s.retries == (p.max_retries + 1U)) && (s.shift_target_gear != s.source_gear);
        s.shift_target_gear = back_possible ? s.source_gear : Gear::Neutral;
      }
      c.sleeve_target_gear = Gear::Neutral;
      break;
    case A::AbortKeepGear:
      // The sleeve has not left the old gear: stay in it and close the clutch again.
      s.shift_target_gear = s.engaged_gear;
      c.sleeve_target_gear = s.engaged_gear;
      c.clutch_target_mm = 0.0F;
      c.clutch_slip_control = true;
      c.sv1_on = gate_valves(s.engaged_gear).sv1_on;
      c.sv2_on = gate_valves(s.engaged_gear).sv2_on;
      break;
    case A::EnterFailsafe:
      c.torque_intervention_active = false;
      c.engine_torque_request_Nm = p.max_torque_Nm;
      c.clutch_target_mm = p.clutch_open_mm;
      c.clutch_slip_control = false;
      c.sleeve_target_gear = Gear::Neutral;
      valves_off(c);
      break;
    case A::None:
    default:
      break;
  }
}

}  // namespace

void gear_shift_init(GearShiftState& state, Gear engaged) {
  state.state = S::Idle;
  state.engaged_gear = engaged;
  state.source_gear = engaged;
  state.shift_target_gear = engaged;
  state.ms_in_state = 0U;
  state.ms_in_shift = 0U;
  state.retries = 0U;
  state.command = ShiftActuatorCommand{
      500.0F, false, 0.0F, false, engaged, false, gate_valves(engaged).sv1_on, gate_valves(engaged).sv2_on};
}

GearShiftOutput gear_shift_step(GearShiftState& state, const GearShiftParams& params, const GearShiftInputs& inputs) {
  state.command.sleeve_trajectory_start = false;  // an edge: one step only
  tick(state.ms_in_state);
  if ((state.state != S::Idle) && (state.state != S::Failsafe)) {
    tick(state.ms_in_shift);
  }
  A action = A::None;
  bool timed_out = false;
  // Bounded: one pass over the table, the first matching row of the current state fires.
  for (uint32_t r = 0U; r < kShiftTransitionCount; ++r) {
    const ShiftTransition& row = kShiftTransitions[r];
    if ((row.state == state.state) && event_holds(row.event, row, state, params, inputs)) {
      if ((row.event == E::SleeveInNeutral) || (row.event == E::TargetIsNeutral)) {
        state.engaged_gear = Gear::Neutral;
      } else if (row.event == E::SleeveEngaged) {
        state.engaged_gear = state.shift_target_gear;
      } else {
        // no change of the engaged gear
      }
      timed_out = (row.event == E::Timeout) || (row.event == E::TimeoutNoGearToKeep);
      apply(row.action, state, params, inputs);
      action = row.action;
      state.state = row.next;
      state.ms_in_state = 0U;
      break;
    }
  }
  if (state.state == S::TorqueUp) {
    // Hand the torque back along a ramp from the intervention level to no limit.
    const float fraction =
        (params.torque_ramp_ms > 0U)
            ? clamp(static_cast<float>(state.ms_in_state) / static_cast<float>(params.torque_ramp_ms), 0.0F, 1.0F)
            : 1.0F;
    state.command.engine_torque_request_Nm = lerp(params.intervention_torque_Nm, params.max_torque_Nm, fraction);
  }
  const bool active = (state.state != S::Idle) && (state.state != S::Failsafe);
  return GearShiftOutput{state.command, state.state,       state.engaged_gear,       state.shift_target_gear,
                         active,        state.ms_in_shift, action == A::FinishShift, timed_out,
                         action};
}

}  // namespace tcu
}  // namespace amtcal
