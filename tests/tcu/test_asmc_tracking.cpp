// Closed-loop tracking of the Fig. 3.1 trajectory on a test plant (SyncRodPlant: 0.9 kg,
// 15 N Coulomb friction, force = 600 N/A x (i - i0)+ per valve, RL coils, 20 sub-steps per
// ms) through the complete actuator control (trajectory -> ASMC or PI -> current loops ->
// duties). Error measure e_NRMS of eq. 3.20 over the whole shift plus 50 ms.
// The PI gains are the best of a grid search on this plant (docs/TCU_CONTROL.md), so the
// comparison is against a tuned baseline, not a strawman.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "actuator_test_plant.hpp"
#include "amtcal/tcu/actuator_control.hpp"

namespace {
using namespace amtcal::tcu;

ActuatorMeasurements measure(const amtcal_test::SyncRodPlant& plant) {
  ActuatorMeasurements m{};
  m.gear_position_mm = static_cast<float>(plant.position_mm);
  m.speed_diff_rad_s = static_cast<float>(plant.speed_diff_rad_s);
  m.pcv1_current_A = static_cast<float>(plant.pcv1.current_A);
  m.pcv2_current_A = static_cast<float>(plant.pcv2.current_A);
  m.battery_voltage_V = 13.5F;
  return m;
}

struct Result {
  double nrms = 0.0;  // eq. 3.20, fraction
  double max_error_mm = 0.0;
  double final_error_mm = 0.0;
  bool pcv2_drove = false;  // PCV2 carried more current than PCV1 on average
};

Result track(const ActuatorCalibration& cal, Gear gear, amtcal_test::SyncRodPlant plant, double noise_mm = 0.0) {
  std::mt19937 rng(11U);
  std::normal_distribution<double> noise(0.0, noise_mm > 0.0 ? noise_mm : 1.0);
  ActuatorControlState st{};
  actuator_control_init(st);
  const ActuatorCommand cmd{SyncMode::Shift, gear, 20.0F, ClutchMode::Off, 0.0F, 0.0F, durations_of(cal.trajectory)};
  const int n = static_cast<int>(cal.trajectory.t1_ms + cal.trajectory.t2_ms + cal.trajectory.t3_ms) + 50;
  double sum_sq = 0.0;
  double tmin = 1e9;
  double tmax = -1e9;
  double i1 = 0.0;
  double i2 = 0.0;
  Result r;
  for (int k = 0; k < n; ++k) {
    ActuatorMeasurements m = measure(plant);
    if (noise_mm > 0.0) {
      m.gear_position_mm += static_cast<float>(noise(rng));
    }
    const ActuatorControlOutput o = actuator_control_step(st, cal, cmd, m);
    plant.advance_1ms(o.pcv1_duty, o.pcv2_duty, 13.5, 20);
    const double e = plant.position_mm - o.position_target_mm;  // true position, not the noisy one
    sum_sq += e * e;
    r.max_error_mm = std::max(r.max_error_mm, std::fabs(e));
    r.final_error_mm = std::fabs(e);
    tmin = std::min(tmin, static_cast<double>(o.position_target_mm));
    tmax = std::max(tmax, static_cast<double>(o.position_target_mm));
    i1 += plant.pcv1.current_A;
    i2 += plant.pcv2.current_A;
  }
  r.nrms = std::sqrt(sum_sq / n) / (tmax - tmin);
  r.pcv2_drove = i2 > i1;
  return r;
}

// The test doubles here are lumped stand-ins for the hydro-mechanical plant; the hand-tuned
// calibration was tuned on them. The shipped default is GA-tuned on the full plant (docs/TUNING.md)
// and is checked there (tests/calib/opt/test_controller_tuning, tests/calib/sil).
ActuatorCalibration with(bool pi, bool fuzzy, bool smpc) {
  ActuatorCalibration c = hand_tuned_actuator_calibration();
  c.use_pi_baseline = pi;
  c.asmc.fuzzy_enabled = fuzzy;
  c.asmc.smpc_enabled = smpc;
  c.asmc.smsc_enabled = false;  // no synchronizer in this plant
  return c;
}

}  // namespace

TEST(AsmcTracking, AsmcTracksFig31BetterThanPiInEveryConfiguration) {
  const amtcal_test::SyncRodPlant plant;
  const Result pi = track(with(true, false, false), Gear::Second, plant);
  const Result full = track(with(false, true, true), Gear::Second, plant);
  const Result no_fuzzy = track(with(false, false, true), Gear::Second, plant);
  const Result no_smpc = track(with(false, true, false), Gear::Second, plant);
  const Result bare = track(with(false, false, false), Gear::Second, plant);
  std::printf("e_NRMS [%%] PI %.3f | ASMC fuzzy+SMPC %.3f, no fuzzy %.3f, no SMPC %.3f, neither %.3f\n",
              100.0 * pi.nrms, 100.0 * full.nrms, 100.0 * no_fuzzy.nrms, 100.0 * no_smpc.nrms, 100.0 * bare.nrms);
  // The PI baseline tracks, but visibly worse (Table 3.7: 1.7 % vs 0.6-0.8 %).
  EXPECT_LT(pi.nrms, 0.03);
  for (const Result& a : {full, no_fuzzy, no_smpc, bare}) {
    EXPECT_LT(a.nrms, 0.75 * pi.nrms);
    EXPECT_LT(a.max_error_mm, pi.max_error_mm);
    EXPECT_LT(a.final_error_mm, 0.1);
  }
  EXPECT_LT(full.nrms, 0.006);  // SPEC §9 target for the GA-tuned ASMC: <= 0.6 %
}

TEST(AsmcTracking, AdaptsToOtherDurations) {
  // §3.4.2: t3 from 80 to 233 ms (t1 200, t2 100) and t2 from 80 to 233 ms (t1 100, t3 100),
  // e_NRMS below 3 %; plus the bench durations 200/500/400 ms of Fig. 3.33.
  const amtcal_test::SyncRodPlant plant;
  const float cases[][3] = {{200.0F, 100.0F, 80.0F},
                            {200.0F, 100.0F, 233.0F},
                            {100.0F, 80.0F, 100.0F},
                            {100.0F, 233.0F, 100.0F},
                            {200.0F, 500.0F, 400.0F}};
  for (const auto& t : cases) {
    ActuatorCalibration c = with(false, true, true);
    c.trajectory.t1_ms = t[0];
    c.trajectory.t2_ms = t[1];
    c.trajectory.t3_ms = t[2];
    const Result r = track(c, Gear::Second, plant);
    EXPECT_LT(r.nrms, 0.03) << t[0] << "/" << t[1] << "/" << t[2];
  }
}

TEST(AsmcTracking, FirstGearIsDrivenByPcv2TowardsSmallerPositions) {
  // Table 2.1: PCV2 engages 1st; with PCV1 raising the position, 1st lies below neutral.
  const Result r = track(with(false, true, true), Gear::First, amtcal_test::SyncRodPlant{});
  EXPECT_TRUE(r.pcv2_drove);
  EXPECT_LT(r.nrms, 0.01);
}

TEST(AsmcTracking, SmpcCorrectsADetentThatPushesTheSleeveAhead) {
  // A detent (66 N peak, SPEC §3.9) that pushes the sleeve towards the gear after its crest:
  // the main valve alone cannot brake (a valve only pushes), the SMPC on the opposite valve
  // must (§3.2: "SMPC corrects timely the position movement").
  amtcal_test::SyncRodPlant plant;
  plant.detent_peak_N = 66.0;
  const Result with_smpc = track(with(false, true, true), Gear::Second, plant);
  const Result without = track(with(false, true, false), Gear::Second, plant);
  std::printf("detent plant e_NRMS [%%]: with SMPC %.3f, without %.3f\n", 100.0 * with_smpc.nrms, 100.0 * without.nrms);
  EXPECT_LT(with_smpc.nrms, 0.5 * without.nrms);
  EXPECT_LT(with_smpc.nrms, 0.05);
}

TEST(AsmcTracking, SwitchedOffPartsOutputNothing) {
  ActuatorCalibration c = with(false, false, false);
  AsmcState st{};
  asmc_init(st);
  // Sleeve 2 mm ahead of the target, locking: SMPC and SMSC would act if enabled.
  const AsmcInputs in{25.0F, 23.0F, -20.0F, -10.0F, true, ValveChannel::Pcv1, 1.0F, 1.0F};
  const AsmcOutput off = asmc_step(st, c.asmc, in);
  EXPECT_EQ(off.smpc_A, 0.0F);
  EXPECT_EQ(off.smsc_A, 0.0F);
  EXPECT_FLOAT_EQ(off.currents.pcv2_A, c.asmc.valves.opening_current_A);
  c.asmc.smpc_enabled = true;
  c.asmc.smsc_enabled = true;
  asmc_init(st);
  const AsmcOutput on = asmc_step(st, c.asmc, in);
  EXPECT_GT(on.smpc_A, 0.0F);  // ahead by more than s_trigger: the opposite valve pushes back
  EXPECT_GT(on.currents.pcv2_A, c.asmc.valves.opening_current_A);
  EXPECT_NE(on.smsc_A, 0.0F);
}

TEST(AsmcTracking, SmscActsOnlyUntilSynchronizedWithinOnePhase2) {
  ActuatorCalibration c = with(false, false, false);
  c.asmc.smsc_enabled = true;
  AsmcState st{};
  asmc_init(st);
  // Locking, on the sync position, delta omega behind its ramp: the SMSC presses (one-sided).
  const AsmcInputs behind{23.0F, 23.0F, -20.0F, -10.0F, true, ValveChannel::Pcv1, 1.0F, 1.0F};
  EXPECT_GT(asmc_step(st, c.asmc, behind).smsc_A, 0.0F);
  // Synchronized (|delta omega| below the inputs' 1 rad/s threshold): the SMSC lets go ...
  const AsmcInputs synchronous{23.0F, 23.0F, -0.5F, -1.0F, true, ValveChannel::Pcv1, 1.0F, 1.0F};
  EXPECT_EQ(asmc_step(st, c.asmc, synchronous).smsc_A, 0.0F);
  EXPECT_TRUE(st.synchronized);
  // ... and stays off on the "second bump" of delta omega for the rest of this phase 2.
  const AsmcInputs bump{23.0F, 23.0F, -3.0F, -0.5F, true, ValveChannel::Pcv1, 1.0F, 1.0F};
  for (int k = 0; k < 20; ++k) EXPECT_EQ(asmc_step(st, c.asmc, bump).smsc_A, 0.0F) << k;
  // A new phase 2 (after leaving it) starts the SMSC again.
  AsmcInputs other_phase = bump;
  other_phase.locking = false;
  asmc_step(st, c.asmc, other_phase);
  EXPECT_FALSE(st.synchronized);
  EXPECT_GT(asmc_step(st, c.asmc, behind).smsc_A, 0.0F);
}

TEST(AsmcTracking, WhileLockingTheMainValvePressesWithAtLeastTheLockingMinimum) {
  // Delta omega ahead of its ramp (-5 against -10 rad/s): the one-sided SMSC adds nothing and the
  // FSMPC on the sync position commands nothing, so only the floor keeps the sleeve on the ring.
  ActuatorCalibration c = with(false, false, false);
  c.asmc.smsc_enabled = true;
  ASSERT_EQ(c.asmc.locking_min_current_A, 0.2F);
  const float i0 = c.asmc.valves.opening_current_A;
  const auto main_valve_A = [&c](float speed_diff_rad_s, bool locking) {
    AsmcState st{};
    asmc_init(st);
    const AsmcInputs in{23.0F, 23.0F, speed_diff_rad_s, -10.0F, locking, ValveChannel::Pcv1, 1.0F, 1.0F};
    AsmcOutput out{};
    for (int k = 0; k < 5; ++k) out = asmc_step(st, c.asmc, in);
    EXPECT_EQ(out.smsc_A, 0.0F);
    return out.currents.pcv1_A;
  };
  EXPECT_FLOAT_EQ(main_valve_A(-5.0F, true), i0 + 0.2F);
  EXPECT_FLOAT_EQ(main_valve_A(-5.0F, false), i0);  // not locking: no floor
  EXPECT_FLOAT_EQ(main_valve_A(-0.5F, true), i0);   // synchronized: the ring releases
  c.asmc.locking_min_current_A = 0.0F;
  EXPECT_FLOAT_EQ(main_valve_A(-5.0F, true), i0);
  // Behind its ramp the SMSC presses harder than the floor, and the floor adds nothing to it.
  c.asmc.locking_min_current_A = 0.2F;
  AsmcState st{};
  asmc_init(st);
  const AsmcInputs behind{23.0F, 23.0F, -40.0F, -10.0F, true, ValveChannel::Pcv1, 1.0F, 1.0F};
  AsmcOutput out{};
  for (int k = 0; k < 20; ++k) out = asmc_step(st, c.asmc, behind);
  ASSERT_GT(out.smsc_A + out.fsmpc_A, 0.2F);
  EXPECT_FLOAT_EQ(out.currents.pcv1_A, i0 + out.smsc_A + out.fsmpc_A);
}

TEST(AsmcTracking, WhileLockingTheFsmpcIgnoresTheRingsDeflection) {
  // A sleeve 0.05 mm beyond the sync position in phase 2 compresses the ring's toothing: the
  // FSMPC's sliding variable stays at zero and its command is the one on the sync position itself
  // (it does not pull back); outside phase 2 the same error is an error (s > 0: ease off).
  ActuatorCalibration c = with(false, false, false);
  c.asmc.smsc_enabled = true;
  struct Fsmpc {
    float s;
    float command_A;
  };
  const auto fsmpc_after = [&c](float position_mm, bool locking) {
    AsmcState st{};
    asmc_init(st);
    const AsmcInputs in{position_mm, 23.0F, -20.0F, -10.0F, locking, ValveChannel::Pcv1, 1.0F, 1.0F};
    AsmcOutput out{};
    for (int k = 0; k < 5; ++k) out = asmc_step(st, c.asmc, in);
    return Fsmpc{st.fsmpc.s, out.fsmpc_A};
  };
  EXPECT_EQ(fsmpc_after(23.05F, true).s, 0.0F);
  EXPECT_EQ(fsmpc_after(23.05F, true).command_A, fsmpc_after(23.0F, true).command_A);
  EXPECT_GT(fsmpc_after(23.05F, false).s, 0.0F);
}

namespace {

struct SyncResult {
  double speed_nrms = 0.0;  // eq. 3.20 with delta omega (Fig. 3.7 ramp) over t2
  double final_speed_diff = 0.0;
  double final_position_mm = 0.0;
};

// Synchronizer with the ring 0.1 mm before the sync position (the synchronization point moves
// with force and oil compression, §6.2.1) and -30 rad/s speed difference (Fig. 3.23 b); the
// lumped gain 2 rad/s^2 per N gives the SPEC §3.9 order of magnitude (1->2 triple cone: about
// 16 N for a 30 rad/s ramp in 100 ms after the friction of the rod).
SyncResult synchronize(bool smsc) {
  ActuatorCalibration cal = hand_tuned_actuator_calibration();
  cal.asmc.smsc_enabled = smsc;
  amtcal_test::SyncRodPlant plant;
  plant.ring_mm = 22.9;
  plant.sync_gain_rad_s2_N = 2.0;
  plant.speed_diff_rad_s = -30.0;
  ActuatorControlState st{};
  actuator_control_init(st);
  const ActuatorCommand cmd{
      SyncMode::Shift, Gear::Second, 20.0F, ClutchMode::Off, 0.0F, 0.0F, durations_of(cal.trajectory)};
  double sum_sq = 0.0;
  int n = 0;
  double w0 = 0.0;
  SyncResult r;
  for (int k = 0; k < 350; ++k) {
    const ActuatorControlOutput o = actuator_control_step(st, cal, cmd, measure(plant));
    plant.advance_1ms(o.pcv1_duty, o.pcv2_duty, 13.5, 20);
    if (o.phase == TrajectoryPhase::Sync) {
      if (n == 0) {
        w0 = st.trajectory.speed_diff_start_rad_s;
      }
      const double e = plant.speed_diff_rad_s - st.reference.speed_diff_rad_s;
      sum_sq += e * e;
      ++n;
    }
  }
  r.speed_nrms = std::sqrt(sum_sq / n) / std::fabs(w0);
  r.final_speed_diff = plant.speed_diff_rad_s;
  r.final_position_mm = plant.position_mm;
  return r;
}

}  // namespace

TEST(AsmcTracking, SmscHoldsTheSpeedDifferenceOnItsRamp) {
  const SyncResult with_smsc = synchronize(true);
  const SyncResult without = synchronize(false);
  std::printf("speed-difference e_NRMS [%%]: with SMSC %.2f, without %.2f\n", 100.0 * with_smsc.speed_nrms,
              100.0 * without.speed_nrms);
  // §3.4.2: e_NRMS of the speed difference below 3 % with the SMSC.
  EXPECT_LT(with_smsc.speed_nrms, 0.03);
  EXPECT_LT(with_smsc.speed_nrms, 0.5 * without.speed_nrms);
  // The shift completes: synchronized, sleeve at the end position (within 0.15 mm, one tenth of
  // the evaluator's 1.5 mm end window; 0.13 mm measured with the one-sided SMSC, whose force
  // stays on the ring until synchronization and so reaches the end position a little later).
  EXPECT_EQ(with_smsc.final_speed_diff, 0.0);
  EXPECT_NEAR(with_smsc.final_position_mm, 30.0, 0.15);
}

namespace {

/// Runs the actuator control with a fixed command from the given start position; returns the
/// lowest position seen and the largest deviation of the reference from expected_target_mm.
struct HoldRun {
  double final_mm;
  double min_mm;
  double max_target_deviation_mm;
  ValveChannel hold_valve;
};

HoldRun run_command(const ActuatorCommand& cmd, double start_mm, int steps, float expected_target_mm) {
  const ActuatorCalibration cal = with(false, true, true);
  amtcal_test::SyncRodPlant plant;
  plant.position_mm = start_mm;
  ActuatorControlState st{};
  actuator_control_init(st);
  HoldRun r{0.0, 1e9, 0.0, ValveChannel::Pcv1};
  for (int k = 0; k < steps; ++k) {
    const ActuatorControlOutput o = actuator_control_step(st, cal, cmd, measure(plant));
    plant.advance_1ms(o.pcv1_duty, o.pcv2_duty, 13.5, 20);
    r.min_mm = std::min(r.min_mm, plant.position_mm);
    r.max_target_deviation_mm =
        std::max(r.max_target_deviation_mm, std::fabs(static_cast<double>(o.position_target_mm - expected_target_mm)));
  }
  r.final_mm = plant.position_mm;
  r.hold_valve = st.hold_valve;
  return r;
}

}  // namespace

TEST(AsmcTracking, HoldModeBringsTheSleeveBackToNeutral) {
  // Out of 2nd (30 mm) back to neutral: the valve pushing down (PCV2) is chosen on entry.
  const HoldRun r = run_command(
      {SyncMode::Hold, Gear::Neutral, 20.0F, ClutchMode::Off, 0.0F, 0.0F, TrajectoryDurations{}}, 30.0, 600, 20.0F);
  EXPECT_EQ(r.hold_valve, ValveChannel::Pcv2);
  EXPECT_NEAR(r.final_mm, 20.0, 0.1);
  EXPECT_GT(r.min_mm, 17.0);  // no run through neutral into the other gate's sync position
}

TEST(AsmcTracking, ShiftIntoNeutralHoldsNeutral) {
  // A Shift command with target Neutral must not run a trajectory towards 1st (PCV2's side).
  const HoldRun r = run_command(
      {SyncMode::Shift, Gear::Neutral, 0.0F, ClutchMode::Off, 0.0F, 0.0F, TrajectoryDurations{}}, 21.0, 400, 20.0F);
  EXPECT_LT(r.max_target_deviation_mm, 1e-6);
  EXPECT_NEAR(r.final_mm, 20.0, 0.1);
}

TEST(AsmcTracking, TracksWithPositionSensorNoise) {
  // §3.4.3 / Fig. 3.29: tracking with measurement noise, here 0.005 mm RMS white noise on the
  // position: e_NRMS of the true position stays below 1 % and below the PI's. (The ASMC is the
  // more noise-sensitive of the two: at about 0.012 mm RMS white noise the PI catches up, at
  // 0.02 mm it is better; docs/TCU_CONTROL.md.)
  const amtcal_test::SyncRodPlant plant;
  const Result asmc = track(with(false, true, true), Gear::Second, plant, 0.005);
  const Result pi = track(with(true, false, false), Gear::Second, plant, 0.005);
  std::printf("with 0.005 mm RMS noise e_NRMS [%%]: ASMC %.3f, PI %.3f\n", 100.0 * asmc.nrms, 100.0 * pi.nrms);
  EXPECT_LT(asmc.nrms, 0.01);
  EXPECT_LT(asmc.nrms, pi.nrms);
}
