// Gear-shift state machine: every transition and every timeout of the table, checked against
// an expectation list written here from the shift sequence (SPEC §4.3) and Table 2.1, and
// complete up- and downshift sequences against a simple actuator/vehicle test double.
#include <gtest/gtest.h>

#include <tuple>
#include <vector>

#include "amtcal/tcu/gate_selection.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/position_trajectory.hpp"
#include "shift_management_driver.hpp"

using namespace amtcal::tcu;
using S = ShiftState;
using E = ShiftEvent;
using A = ShiftAction;

namespace {

using amtcal::tcu::testing_support::ActuatorDouble;

constexpr float kMiddlePickTrajectory_ms = 92.0F + 182.0F + 84.0F;  // t1 + t2 + t3 of the running shift

struct Rig {
  GearShiftParams params = default_gear_shift_params();
  GearShiftState sm{};
  ActuatorDouble act;
  GearShiftOutput out{};
  std::vector<S> visited;
  explicit Rig(Gear start) {
    gear_shift_init(sm, start);
    act.sleeve = start;
    act.sleeve_goal = start;
  }
  void step(Gear target, bool permitted = true) {
    out = gear_shift_step(sm, params, GearShiftInputs{target, permitted, act.feedback(), kMiddlePickTrajectory_ms});
    act.update(out.command);
    if (visited.empty() || visited.back() != out.state) visited.push_back(out.state);
  }
  /// Runs until Idle (or Failsafe) again; returns the steps taken.
  int shift_to(Gear target, int limit = 5000) {
    visited.clear();
    step(target);
    int k = 1;
    while (out.state != S::Idle && out.state != S::Failsafe && k < limit) {
      step(target);
      ++k;
    }
    return k;
  }
};

}  // namespace

TEST(GearShiftStateMachine, TableMatchesTheSpecifiedSequence) {
  // Written from the shift sequence (torque down, clutch open, sleeve to neutral, gate,
  // synchronize, clutch close, torque up) and the fault handling of docs/DIAGNOSTICS.md.
  const std::vector<std::tuple<S, E, A, S, int>> expected = {
      {S::Idle, E::ShiftRequested, A::StartShift, S::TorqueDown, 0},
      {S::TorqueDown, E::TorqueReduced, A::OpenClutch, S::ClutchOpen, 0},
      {S::TorqueDown, E::Timeout, A::AbortKeepGear, S::ClutchClose, 150},
      {S::ClutchOpen, E::ClutchOpened, A::SleeveToNeutral, S::SleeveToNeutral, 0},
      {S::ClutchOpen, E::Timeout, A::AbortKeepGear, S::ClutchClose, 200},
      {S::SleeveToNeutral, E::TargetIsNeutral, A::CloseClutch, S::ClutchClose, 0},
      {S::SleeveToNeutral, E::SleeveInNeutral, A::SelectGate, S::GateSelect, 0},
      {S::SleeveToNeutral, E::TimeoutNoGearToKeep, A::EnterFailsafe, S::Failsafe, 300},
      {S::SleeveToNeutral, E::Timeout, A::AbortKeepGear, S::ClutchClose, 300},
      {S::GateSelect, E::GateSelected, A::StartSynchronization, S::Synchronize, 0},
      {S::GateSelect, E::Timeout, A::HandleTimeout, S::SleeveToNeutral, 200},
      {S::Synchronize, E::SleeveEngaged, A::CloseClutch, S::ClutchClose, 0},
      {S::Synchronize, E::Timeout, A::HandleTimeout, S::SleeveToNeutral, kTimeoutFollowsTrajectory},
      {S::ClutchClose, E::ClutchClosedSynced, A::RampTorqueUp, S::TorqueUp, 0},
      {S::ClutchClose, E::Timeout, A::RampTorqueUp, S::TorqueUp, 800},
      {S::TorqueUp, E::TorqueRampDone, A::FinishShift, S::Idle, 0},
      {S::Failsafe, E::ShiftRequested, A::StartShift, S::TorqueDown, 0},
  };
  const ShiftTransitionTable& t = shift_transition_table();
  ASSERT_EQ(expected.size(), kShiftTransitionCount);
  for (uint32_t r = 0; r < kShiftTransitionCount; ++r) {
    const auto& [st, ev, ac, nx, to] = expected[r];
    EXPECT_EQ(t[r].state, st) << r;
    EXPECT_EQ(t[r].event, ev) << r;
    EXPECT_EQ(t[r].action, ac) << r;
    EXPECT_EQ(t[r].next, nx) << r;
    EXPECT_EQ(t[r].timeout_ms, to) << r;
  }
  // Every state but Idle, TorqueUp (left by time) and Failsafe (left by a request) has a
  // timeout; every state is entered.
  for (uint32_t s = 0; s < kShiftStateCount; ++s) {
    bool has_timeout = false, entered = (s == 0U);
    for (const ShiftTransition& row : t) {
      has_timeout = has_timeout || (static_cast<uint32_t>(row.state) == s && row.event == E::Timeout);
      entered = entered || (static_cast<uint32_t>(row.next) == s);
    }
    EXPECT_EQ(has_timeout, s != static_cast<uint32_t>(S::Idle) && s != static_cast<uint32_t>(S::TorqueUp) &&
                               s != static_cast<uint32_t>(S::Failsafe))
        << s;
    EXPECT_TRUE(entered) << s;
  }
}

namespace {
/// Puts the machine into `state` in the middle of a 2 -> 3 shift.
GearShiftState in_state(S state, Gear engaged, Gear target) {
  GearShiftState s{};
  gear_shift_init(s, engaged);
  s.state = state;
  s.source_gear = Gear::Second;
  s.shift_target_gear = target;
  s.command.torque_intervention_active = state != S::Idle;
  return s;
}
ShiftFeedback none() { return ShiftFeedback{false, false, false, false, false, false, false}; }
}  // namespace

TEST(GearShiftStateMachine, EveryTransitionFiresOnItsEventWithItsAction) {
  const GearShiftParams p = default_gear_shift_params();
  struct Case {
    S from;
    Gear engaged;
    Gear target;
    ShiftFeedback fb;
    S next;
    A action;
  };
  ShiftFeedback torque = none();
  torque.torque_reduced = true;
  ShiftFeedback open = none();
  open.clutch_open = true;
  ShiftFeedback neutral = none();
  neutral.sleeve_in_neutral = true;
  ShiftFeedback gate = none();
  gate.gate_selected = true;
  ShiftFeedback engaged = none();
  engaged.sleeve_engaged = true;
  ShiftFeedback closed = none();
  closed.clutch_closed = true;
  closed.speeds_synchronized = true;
  ShiftFeedback closed_slipping = none();
  closed_slipping.clutch_closed = true;
  const Case cases[] = {
      {S::Idle, Gear::Second, Gear::Third, none(), S::TorqueDown, A::StartShift},
      {S::TorqueDown, Gear::Second, Gear::Third, torque, S::ClutchOpen, A::OpenClutch},
      {S::ClutchOpen, Gear::Second, Gear::Third, open, S::SleeveToNeutral, A::SleeveToNeutral},
      {S::SleeveToNeutral, Gear::Second, Gear::Third, neutral, S::GateSelect, A::SelectGate},
      {S::SleeveToNeutral, Gear::Second, Gear::Neutral, neutral, S::ClutchClose, A::CloseClutch},
      {S::GateSelect, Gear::Neutral, Gear::Third, gate, S::Synchronize, A::StartSynchronization},
      {S::Synchronize, Gear::Neutral, Gear::Third, engaged, S::ClutchClose, A::CloseClutch},
      {S::ClutchClose, Gear::Third, Gear::Third, closed, S::TorqueUp, A::RampTorqueUp},
      {S::ClutchClose, Gear::Third, Gear::Third, closed_slipping, S::ClutchClose, A::None},  // still slipping
      {S::Failsafe, Gear::Neutral, Gear::First, none(), S::TorqueDown, A::StartShift},
  };
  for (const Case& c : cases) {
    GearShiftState s = in_state(c.from, c.engaged, c.target);
    const GearShiftOutput out = gear_shift_step(s, p, GearShiftInputs{c.target, true, c.fb, kMiddlePickTrajectory_ms});
    EXPECT_EQ(out.state, c.next) << static_cast<int>(c.from);
    EXPECT_EQ(out.action, c.action) << static_cast<int>(c.from);
    switch (c.action) {
      case A::StartShift:
        EXPECT_TRUE(out.command.torque_intervention_active);
        EXPECT_FLOAT_EQ(out.command.engine_torque_request_Nm, p.intervention_torque_Nm);
        EXPECT_EQ(out.shift_target_gear, c.target);
        break;
      case A::OpenClutch:
        EXPECT_FLOAT_EQ(out.command.clutch_target_mm, p.clutch_open_mm);
        break;
      case A::SleeveToNeutral:
        EXPECT_EQ(out.command.sleeve_target_gear, Gear::Neutral);
        break;
      case A::SelectGate:  // Table 2.1: 3rd gear -> SV1 and SV2 energized
        EXPECT_TRUE(out.command.sv1_on);
        EXPECT_TRUE(out.command.sv2_on);
        EXPECT_EQ(out.engaged_gear, Gear::Neutral);
        break;
      case A::StartSynchronization:
        EXPECT_EQ(out.command.sleeve_target_gear, Gear::Third);
        EXPECT_TRUE(out.command.sleeve_trajectory_start);
        break;
      case A::CloseClutch:
        EXPECT_FLOAT_EQ(out.command.clutch_target_mm, 0.0F);
        EXPECT_TRUE(out.command.clutch_slip_control);
        // Valves as Table 2.1 for the engaged gear: 3rd both on, neutral both off.
        EXPECT_EQ(out.command.sv1_on, c.target == Gear::Third);
        EXPECT_EQ(out.command.sv2_on, c.target == Gear::Third);
        EXPECT_EQ(out.engaged_gear, c.target);
        break;
      default:
        break;
    }
  }
  // Torque hand-back: a ramp over torque_ramp_ms, then FinishShift to Idle.
  GearShiftState s = in_state(S::TorqueUp, Gear::Third, Gear::Third);
  GearShiftOutput out{};
  for (uint16_t k = 1; k <= p.torque_ramp_ms; ++k) {
    out = gear_shift_step(s, p, GearShiftInputs{Gear::Third, true, none(), kMiddlePickTrajectory_ms});
    if (k < p.torque_ramp_ms) {
      EXPECT_EQ(out.state, S::TorqueUp);
      EXPECT_NEAR(out.command.engine_torque_request_Nm,
                  p.intervention_torque_Nm + (p.max_torque_Nm - p.intervention_torque_Nm) * k / p.torque_ramp_ms, 1e-3);
    }
  }
  EXPECT_EQ(out.state, S::Idle);
  EXPECT_TRUE(out.shift_finished);
  EXPECT_FALSE(out.command.torque_intervention_active);
  // No request without permission, none for the engaged gear.
  GearShiftState idle = in_state(S::Idle, Gear::Second, Gear::Second);
  EXPECT_EQ(gear_shift_step(idle, p, GearShiftInputs{Gear::Third, false, none(), kMiddlePickTrajectory_ms}).state,
            S::Idle);
  EXPECT_EQ(gear_shift_step(idle, p, GearShiftInputs{Gear::Second, true, none(), kMiddlePickTrajectory_ms}).state,
            S::Idle);
}

TEST(GearShiftStateMachine, EveryTimeoutFiresAfterItsTime) {
  const GearShiftParams p = default_gear_shift_params();
  struct Case {
    S state;
    uint32_t timeout_ms;
    Gear engaged;
    Gear target;
    S next;
    A action;
    float trajectory_total_ms;  // t1 + t2 + t3 of the running shift
  };
  // Synchronize follows the trajectory: t1 + t2 + t3 (the last partial ms counted whole) plus the
  // calibrated margin, so even three phases of kTrajectoryMaxDuration_ms are not cut short.
  const uint32_t margin = p.synchronize_margin_ms;
  const float longest = 3.0F * kTrajectoryMaxDuration_ms;
  const Case cases[] = {
      {S::TorqueDown, 150, Gear::Second, Gear::Third, S::ClutchClose, A::AbortKeepGear, 0.0F},
      {S::ClutchOpen, 200, Gear::Second, Gear::Third, S::ClutchClose, A::AbortKeepGear, 0.0F},
      {S::SleeveToNeutral, 300, Gear::Second, Gear::Third, S::ClutchClose, A::AbortKeepGear, 0.0F},
      {S::SleeveToNeutral, 300, Gear::Neutral, Gear::Third, S::Failsafe, A::EnterFailsafe, 0.0F},
      {S::GateSelect, 200, Gear::Neutral, Gear::Third, S::SleeveToNeutral, A::HandleTimeout, 0.0F},
      {S::Synchronize, 358 + margin, Gear::Neutral, Gear::Third, S::SleeveToNeutral, A::HandleTimeout, 358.0F},
      {S::Synchronize, 686 + margin, Gear::Neutral, Gear::Third, S::SleeveToNeutral, A::HandleTimeout, 685.5F},
      {S::Synchronize, 6000 + margin, Gear::Neutral, Gear::Third, S::SleeveToNeutral, A::HandleTimeout, longest},
      {S::ClutchClose, 800, Gear::Third, Gear::Third, S::TorqueUp, A::RampTorqueUp, 0.0F},
  };
  for (const Case& c : cases) {
    GearShiftState s = in_state(c.state, c.engaged, c.target);
    GearShiftOutput out{};
    const GearShiftInputs in{c.target, true, none(), c.trajectory_total_ms};
    for (uint32_t k = 0; k < c.timeout_ms; ++k) {
      out = gear_shift_step(s, p, in);
      ASSERT_EQ(out.state, c.state) << "left early, state " << static_cast<int>(c.state) << " at " << k;
    }
    out = gear_shift_step(s, p, in);
    EXPECT_EQ(out.state, c.next) << static_cast<int>(c.state);
    EXPECT_EQ(out.action, c.action) << static_cast<int>(c.state);
    EXPECT_TRUE(out.shift_timed_out);
  }
}

TEST(GearShiftStateMachine, FullUpshiftsAndDownshiftsWithGateChanges) {
  Rig rig(Gear::Neutral);
  rig.act.sleeve = Gear::Neutral;
  const std::vector<S> full = {S::TorqueDown,  S::ClutchOpen,  S::SleeveToNeutral, S::GateSelect,
                               S::Synchronize, S::ClutchClose, S::TorqueUp,        S::Idle};
  const Gear sequence[] = {Gear::First,  Gear::Second, Gear::Third,  Gear::Fourth, Gear::Fifth,
                           Gear::Fourth, Gear::Third,  Gear::Second, Gear::First};
  Gear from = Gear::Neutral;
  for (const Gear to : sequence) {
    SCOPED_TRACE(testing::Message() << static_cast<int>(from) << "->" << static_cast<int>(to));
    int gate_ms = 0, starts = 0, k = 0;
    bool intervention_seen = false;
    rig.visited.clear();
    do {
      rig.step(to);
      ++k;
      if (rig.out.state == S::GateSelect) ++gate_ms;
      if (rig.out.command.sleeve_trajectory_start) {
        ++starts;
        // Table 2.1 gate of the target while the sleeve moves in.
        EXPECT_EQ(rig.out.command.sv1_on, to == Gear::Third || to == Gear::Fourth);
        EXPECT_EQ(rig.out.command.sv2_on, to == Gear::Third || to == Gear::Fourth || to == Gear::Fifth);
      }
      intervention_seen = intervention_seen || rig.out.command.torque_intervention_active;
    } while (rig.out.state != S::Idle && k < 3000);
    EXPECT_EQ(rig.visited, full);
    EXPECT_EQ(rig.out.engaged_gear, to);
    EXPECT_EQ(rig.act.sleeve, to);
    EXPECT_EQ(starts, 1);
    EXPECT_TRUE(intervention_seen);
    EXPECT_FALSE(rig.out.command.torque_intervention_active);
    EXPECT_EQ(rig.out.command.sv1_on, gate_valves(to).sv1_on) << "valves as Table 2.1 in gear";
    EXPECT_EQ(rig.out.command.sv2_on, gate_valves(to).sv2_on);
    EXPECT_LT(k, 1500) << "faster than the DEM's shift timeout";
    // The gate cylinder only has to move where Table 2.1 changes the switch valves:
    // 2<->3, 4<->5 (and N->1 needs none).
    const bool change = (from == Gear::Second && to == Gear::Third) || (from == Gear::Third && to == Gear::Second) ||
                        (from == Gear::Fourth && to == Gear::Fifth) || (from == Gear::Fifth && to == Gear::Fourth);
    EXPECT_EQ(gate_changes(from, to), change);
    if (change) {
      EXPECT_GE(gate_ms, 45);
    } else {
      EXPECT_LE(gate_ms, 1);
    }
    from = to;
  }
}

TEST(GearShiftStateMachine, ShiftToNeutralSkipsGateAndSynchronization) {
  Rig rig(Gear::Third);
  rig.shift_to(Gear::Neutral);
  EXPECT_EQ(rig.visited,
            (std::vector<S>{S::TorqueDown, S::ClutchOpen, S::SleeveToNeutral, S::ClutchClose, S::TorqueUp, S::Idle}));
  EXPECT_EQ(rig.out.engaged_gear, Gear::Neutral);
}

TEST(GearShiftStateMachine, BlockedSynchronizerRetriesOnceThenGoesBackToThePreviousGear) {
  Rig rig(Gear::Second);
  rig.act.unreachable[3] = true;
  std::vector<Gear> trajectory_targets;
  int timeouts = 0;
  rig.step(Gear::Third);
  for (int k = 0; k < 6000 && rig.out.state != S::Idle; ++k) {
    rig.step(Gear::Third);
    if (rig.out.command.sleeve_trajectory_start) trajectory_targets.push_back(rig.out.command.sleeve_target_gear);
    timeouts += rig.out.shift_timed_out ? 1 : 0;
  }
  // 3rd, retry 3rd, then back to 2nd which engages.
  EXPECT_EQ(trajectory_targets, (std::vector<Gear>{Gear::Third, Gear::Third, Gear::Second}));
  EXPECT_EQ(timeouts, 2);
  EXPECT_EQ(rig.out.state, S::Idle);
  EXPECT_EQ(rig.out.engaged_gear, Gear::Second);
}

TEST(GearShiftStateMachine, NoGearReachableEndsInNeutralThenFailsafe) {
  Rig rig(Gear::Second);
  rig.act.unreachable[2] = true;
  rig.act.unreachable[3] = true;
  std::vector<Gear> trajectory_targets;
  rig.step(Gear::Third);
  for (int k = 0; k < 8000 && rig.out.state != S::Idle && rig.out.state != S::Failsafe; ++k) {
    rig.step(Gear::Third);
    if (rig.out.command.sleeve_trajectory_start) trajectory_targets.push_back(rig.out.command.sleeve_target_gear);
  }
  // 3rd, 3rd again, 2nd: all fail; the fallback target neutral needs no synchronization.
  EXPECT_EQ(trajectory_targets, (std::vector<Gear>{Gear::Third, Gear::Third, Gear::Second}));
  EXPECT_EQ(rig.out.state, S::Idle);
  EXPECT_EQ(rig.out.engaged_gear, Gear::Neutral);
  // A broken gate sensor: 3rd, retry, 2nd all time out in GateSelect; the shift ends in
  // neutral with the clutch closed.
  Rig gate(Gear::Second);
  gate.act.gate_sensor_broken = true;
  gate.shift_to(Gear::Third, 8000);
  EXPECT_EQ(gate.out.state, S::Idle);
  EXPECT_EQ(gate.out.engaged_gear, Gear::Neutral);
  // A sleeve jammed between neutral and the blocked gear: no gear to keep, so failsafe.
  Rig stuck(Gear::Second);
  stuck.act.unreachable[3] = true;
  stuck.act.jam_when_blocked = true;
  stuck.shift_to(Gear::Third, 8000);
  EXPECT_EQ(stuck.out.state, S::Failsafe);
  EXPECT_FALSE(stuck.out.command.torque_intervention_active);
  EXPECT_FLOAT_EQ(stuck.out.command.clutch_target_mm, stuck.params.clutch_open_mm);
  EXPECT_EQ(stuck.out.command.sleeve_target_gear, Gear::Neutral);
  EXPECT_FALSE(stuck.out.command.sv1_on || stuck.out.command.sv2_on);
  EXPECT_FALSE(stuck.out.shift_active);
  // Failsafe is left by a new request.
  stuck.act.limbo = false;
  stuck.act.unreachable[3] = false;
  stuck.shift_to(Gear::Second, 8000);
  EXPECT_EQ(stuck.out.state, S::Idle);
  EXPECT_EQ(stuck.out.engaged_gear, Gear::Second);
}

TEST(GearShiftStateMachine, GateValvesFollowTable21) {
  const bool sv1[7] = {false, false, false, true, true, false, true};
  const bool sv2[7] = {false, false, false, true, true, true, false};
  const ShiftValve pcv[7] = {ShiftValve::None, ShiftValve::Pcv2, ShiftValve::Pcv1, ShiftValve::Pcv2,
                             ShiftValve::Pcv1, ShiftValve::Pcv2, ShiftValve::Pcv2};
  for (int g = 0; g < 7; ++g) {
    EXPECT_EQ(gate_valves(static_cast<Gear>(g)).sv1_on, sv1[g]) << g;
    EXPECT_EQ(gate_valves(static_cast<Gear>(g)).sv2_on, sv2[g]) << g;
    EXPECT_EQ(gate_valves(static_cast<Gear>(g)).pushing_valve, pcv[g]) << g;
  }
}
