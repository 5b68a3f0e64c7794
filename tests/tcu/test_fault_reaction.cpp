// Reaction policy: the escalation order, the context rules (low speed, over-rev, broken
// actuator), the highest-level-wins rule and latching over the operation cycle.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/tcu/dem.hpp"
#include "amtcal/tcu/fault_reaction.hpp"

using namespace amtcal::tcu;

namespace {

/// Engine speed in gear g at v km/h from the ratios (3rd: 1.182, final drive 3.33, r 0.279 m).
double rpm_third(double v_kmh) { return (v_kmh / 3.6) / 0.279 * 60.0 / (2.0 * M_PI) * 3.33 * 1.182; }

struct Rig {
  DemParams dem_params = default_dem_params();
  DemState dem{};
  FaultReactionParams params = default_fault_reaction_params();
  FaultReactionState state{};
  Rig() {
    dem_init(dem);
    fault_reaction_init(state);
  }
  void report(DemEvent e, DemReport r) {
    dem_report(dem, dem_params, e, r, DemFreezeFrame{0U, 0, 0, 0, 0, 0, 0, Gear::Neutral, Gear::Neutral, false});
  }
  FaultReactionOutput step(float v_kmh, Gear g) { return fault_reaction_step(state, params, dem, v_kmh, g); }
};

}  // namespace

TEST(FaultReaction, NoFaultPermitsShifting) {
  Rig rig;
  const FaultReactionOutput out = rig.step(50.0F, Gear::Third);
  EXPECT_EQ(out.requested, FaultReaction::None);
  EXPECT_EQ(out.effective, FaultReaction::None);
  EXPECT_TRUE(out.shift_permitted);
  EXPECT_TRUE(out.shift_actuator_usable);
  EXPECT_FALSE(out.open_clutch);
  EXPECT_FALSE(out.force_gear);
}

TEST(FaultReaction, ShiftTimeoutEscalatesInTheDefinedOrder) {
  // Each failed shift (qualified failure) moves one step; a successful shift in between
  // clears testFailed but not the count. At 5 km/h the last step is reachable.
  Rig rig;
  const FaultReaction order[] = {FaultReaction::RetryShift,        FaultReaction::PreviousGear,
                                 FaultReaction::HoldGear,          FaultReaction::LimpHome,
                                 FaultReaction::ClutchOpenNeutral, FaultReaction::ClutchOpenNeutral};
  for (const FaultReaction expected : order) {
    rig.report(DemEvent::ShiftTimeout, DemReport::Failed);
    const FaultReactionOutput out = rig.step(5.0F, Gear::Second);
    EXPECT_EQ(out.requested, expected);
    EXPECT_EQ(out.effective, expected);
    rig.report(DemEvent::ShiftTimeout, DemReport::Passed);
    EXPECT_EQ(rig.step(5.0F, Gear::Second).requested, FaultReaction::None) << "not latched: healed";
  }
  // What each level commands.
  Rig r2;
  r2.report(DemEvent::ShiftTimeout, DemReport::Failed);
  FaultReactionOutput out = r2.step(40.0F, Gear::Second);
  EXPECT_TRUE(out.retry_shift);
  EXPECT_TRUE(out.shift_permitted);
  r2.report(DemEvent::ShiftTimeout, DemReport::Passed);
  r2.step(40.0F, Gear::Second);
  r2.report(DemEvent::ShiftTimeout, DemReport::Failed);
  out = r2.step(40.0F, Gear::Second);
  EXPECT_TRUE(out.return_to_previous_gear);
  EXPECT_FALSE(out.retry_shift);
  r2.report(DemEvent::ShiftTimeout, DemReport::Passed);
  r2.step(40.0F, Gear::Second);
  r2.report(DemEvent::ShiftTimeout, DemReport::Failed);
  out = r2.step(40.0F, Gear::Second);
  EXPECT_EQ(out.effective, FaultReaction::HoldGear);
  EXPECT_FALSE(out.shift_permitted);
  EXPECT_FALSE(out.force_gear);
  r2.report(DemEvent::ShiftTimeout, DemReport::Passed);
  r2.step(40.0F, Gear::Second);
  r2.report(DemEvent::ShiftTimeout, DemReport::Failed);
  out = r2.step(40.0F, Gear::Second);
  EXPECT_EQ(out.effective, FaultReaction::LimpHome);
  EXPECT_TRUE(out.force_gear);
  EXPECT_EQ(out.forced_gear, Gear::Third);
  // A new operation cycle starts the ladder again.
  fault_reaction_restart_operation_cycle(r2.state);
  dem_restart_operation_cycle(r2.dem, r2.dem_params);
  r2.report(DemEvent::ShiftTimeout, DemReport::Passed);
  r2.step(40.0F, Gear::Second);
  r2.report(DemEvent::ShiftTimeout, DemReport::Failed);
  EXPECT_EQ(r2.step(40.0F, Gear::Second).requested, FaultReaction::RetryShift);
}

TEST(FaultReaction, ClutchOpenNeutralOnlyAtLowSpeed) {
  Rig rig;
  rig.params.event[dem_index(DemEvent::ShiftTimeout)].first = FaultReaction::ClutchOpenNeutral;
  rig.report(DemEvent::ShiftTimeout, DemReport::Failed);
  FaultReactionOutput out = rig.step(60.0F, Gear::Fourth);
  EXPECT_EQ(out.requested, FaultReaction::ClutchOpenNeutral);
  EXPECT_EQ(out.effective, FaultReaction::LimpHome) << "too fast to roll in neutral";
  EXPECT_FALSE(out.open_clutch);
  EXPECT_EQ(out.forced_gear, Gear::Third);
  out = rig.step(10.0F, Gear::First);
  EXPECT_EQ(out.effective, FaultReaction::ClutchOpenNeutral);
  EXPECT_TRUE(out.open_clutch);
  EXPECT_TRUE(out.force_gear);
  EXPECT_EQ(out.forced_gear, Gear::Neutral);
}

TEST(FaultReaction, LimpHomeNeverOverRevs) {
  Rig rig;
  rig.report(DemEvent::CanTimeoutEms, DemReport::Failed);  // LimpHome
  // 3rd at 150 km/h: rpm_third = 5600 <= 6000 -> limp-home gear; at 170 km/h 6350 -> hold.
  ASSERT_LE(rpm_third(150.0), 6000.0);
  ASSERT_GT(rpm_third(170.0), 6000.0);
  FaultReactionOutput out = rig.step(150.0F, Gear::Fifth);
  EXPECT_EQ(out.effective, FaultReaction::LimpHome);
  EXPECT_EQ(out.forced_gear, Gear::Third);
  out = rig.step(170.0F, Gear::Fifth);
  EXPECT_EQ(out.effective, FaultReaction::HoldGear);
  EXPECT_FALSE(out.force_gear);
  EXPECT_FALSE(out.shift_permitted);
  // At walking pace limp home drives off in 1st (10 km/h in 1st: 1094 1/min).
  out = rig.step(5.0F, Gear::Neutral);
  EXPECT_EQ(out.effective, FaultReaction::LimpHome);
  EXPECT_EQ(out.forced_gear, Gear::First);
}

TEST(FaultReaction, BrokenShiftActuatorHoldsTheGearAndOpensTheClutchAgainstOverRev) {
  Rig rig;
  for (int k = 0; k < 10; ++k) {
    rig.report(DemEvent::Pcv2OpenCircuit, DemReport::Prefailed);
  }
  rig.report(DemEvent::SpeedPlausibility, DemReport::Failed);  // would ask for limp home
  FaultReactionOutput out = rig.step(50.0F, Gear::Second);
  EXPECT_EQ(out.requested, FaultReaction::LimpHome);
  EXPECT_EQ(out.effective, FaultReaction::HoldGear) << "limp home needs the shift actuator";
  EXPECT_FALSE(out.shift_actuator_usable);
  EXPECT_FALSE(out.open_clutch);
  // Downhill in the held 2nd gear, 100 km/h = 6190 1/min: only opening the clutch helps.
  out = rig.step(100.0F, Gear::Second);
  EXPECT_TRUE(out.open_clutch);
}

TEST(FaultReaction, HighestActiveLevelWins) {
  Rig rig;
  rig.report(DemEvent::CanTimeoutEsc, DemReport::Failed);  // None (DTC only)
  EXPECT_EQ(rig.step(30.0F, Gear::Third).requested, FaultReaction::None);
  EXPECT_TRUE(rig.step(30.0F, Gear::Third).shift_permitted);
  for (int k = 0; k < 200; ++k) {
    rig.report(DemEvent::AccumulatorPressureLow, DemReport::Prefailed);
  }
  EXPECT_EQ(rig.step(30.0F, Gear::Third).requested, FaultReaction::HoldGear);
  rig.report(DemEvent::CanTimeoutEms, DemReport::Failed);
  EXPECT_EQ(rig.step(30.0F, Gear::Third).requested, FaultReaction::LimpHome);
  EXPECT_EQ(rig.step(30.0F, Gear::Third).effective, FaultReaction::HoldGear) << "pressure blocks the shift";
}

TEST(FaultReaction, LatchedReactionsOutliveHealingUntilTheCycleEnds) {
  Rig rig;
  rig.report(DemEvent::StepOverrun, DemReport::Failed);
  rig.report(DemEvent::StepOverrun, DemReport::Passed);
  EXPECT_EQ(rig.step(30.0F, Gear::Third).requested, FaultReaction::HoldGear) << "latched";
  // Pressure low is not latched: healed -> released.
  Rig p;
  p.report(DemEvent::AccumulatorPressureLow, DemReport::Failed);
  EXPECT_EQ(p.step(30.0F, Gear::Third).requested, FaultReaction::HoldGear);
  p.report(DemEvent::AccumulatorPressureLow, DemReport::Passed);
  EXPECT_EQ(p.step(30.0F, Gear::Third).requested, FaultReaction::None);
  // The next operation cycle releases the latch.
  dem_restart_operation_cycle(rig.dem, rig.dem_params);
  fault_reaction_restart_operation_cycle(rig.state);
  EXPECT_EQ(rig.step(30.0F, Gear::Third).requested, FaultReaction::None);
}

TEST(FaultReaction, WarningLampFollowsConfirmedDtcs) {
  Rig rig;
  EXPECT_FALSE(rig.step(0.0F, Gear::Neutral).warning_lamp);
  rig.report(DemEvent::ShiftTimeout, DemReport::Failed);
  EXPECT_TRUE(rig.step(0.0F, Gear::Neutral).warning_lamp);
}
