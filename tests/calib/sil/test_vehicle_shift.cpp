// SiL run kind (b): the complete TCU step against the plant with engine, driveline and vehicle,
// CAN inputs as E2E-protected frames through the TCU's own codec.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "amtcal/calib/sil/vehicle_shift.hpp"
#include "amtcal/plant/driveline.hpp"
#include "vehicle_test_support.hpp"

using namespace amtcal::calib;
using amtcal::calib::testing::engagement_stages_in_order;

TEST(VehicleShift, ThesisDefaultLaunchAndPowerUpshift1To2CompletesAsInFig2_33) {
  // Launch from standstill (30 % pedal), drive in 1st (20 % pedal, positive engine torque), the
  // strategy's power upshift 1->2 at about 1660 1/min on a flat road (thesis §2.3, Fig. 2.33).
  const amtcal::plant::PlantParams params = amtcal::plant::lupo_amt_parameters();
  TraceRecorder rec;
  const VehicleShiftResult r = run_vehicle_shift(params, default_vehicle_shift_setup(), &rec);
  ASSERT_FALSE(r.error.has_value()) << r.error->describe();
  EXPECT_TRUE(r.can_always_valid);
  ASSERT_TRUE(r.trigger_s.has_value());
  ASSERT_TRUE(r.synchronized_s.has_value()) << "2nd engaged with the clutch closed and the engine synchronized";
  // The state machine's sequence, once for the engagement of 1st at standstill and once for the
  // 1->2 shift: TorqueDown, ClutchOpen, SleeveToNeutral, GateSelect, Synchronize, ClutchClose,
  // TorqueUp, Idle (ShiftState ids 1..7, 0) — no abort, no retry, no failsafe.
  const std::vector<int> one_shift{1, 2, 3, 4, 5, 6, 7, 0};
  std::vector<int> two_shifts(one_shift);
  two_shifts.insert(two_shifts.end(), one_shift.begin(), one_shift.end());
  EXPECT_EQ(r.shift_states, two_shifts);
  // Completed: 2nd engaged (plant and TCU), clutch closed, engine and input shaft together, no DTC.
  EXPECT_EQ(r.final_engaged_gear, 2);
  EXPECT_EQ(r.final_tcu_gear, 2);
  EXPECT_LE(r.final_clutch_position_mm, 0.3);
  EXPECT_LT(std::abs(r.final_slip_rpm), 30.0);
  EXPECT_EQ(r.max_dtc_count, 0);
  EXPECT_EQ(r.max_fault_reaction_level, 0);
  // A power shift at the thesis's shift speed: positive engine torque, n1 within 5 % of 1660 1/min.
  EXPECT_GT(r.engine_torque_at_trigger_Nm, 0.0);
  EXPECT_NEAR(r.n1_at_trigger_rpm, 1660.0, 0.05 * 1660.0);
  // n1 after the shift: the output speed through i2 instead of i1 (Table A.1: 43/22, 38/11),
  // less what the car loses while the traction is interrupted (rolling, air: < 10 % here).
  const auto& ratio = params.gearbox.forward_ratio;
  const double n1_through_i2_rpm = r.n1_at_trigger_rpm * ratio[1] / ratio[0];
  EXPECT_GT(r.n1_at_engine_sync_rpm, n1_through_i2_rpm * 0.90);
  // Upper bound: the car can gain speed before the engine is synchronized, because this TCU
  // re-engages the clutch with slip (ClutchClose slip ramp) while the engine still turns
  // faster than n1: the engine (zero torque during the intervention) gives the car the
  // momentum J_e * delta omega_e through the clutch. With the clutch closed at the trigger
  // n_e = n1, and n_e does not rise during the intervention, so delta n_e <= n1_trigger -
  // n1_through_i2. Loss-free, that impulse through i2 * i0 to the wheels raises n1 by at most
  // delta n1 = J_e * delta n_e * (i2 i0)^2 / (r^2 m_eq) (m_eq: car, undriven and driven wheels;
  // the shafts' own inertia and the road load only lower it): about 43 1/min (4.5 %) here.
  // The 1 % on top: the torque ramp-down after the trigger still drives the car (0.09 m/s^2
  // for ~15 ms) and the shuffle mode swings n1 by a few 1/min around n2 * i2.
  const amtcal::plant::DrivelineParams& dl = params.driveline;
  const double r_m = dl.vehicle.tyre_dynamic_radius_m;
  const double i2_i0 = ratio[1] * params.gearbox.final_drive_ratio;
  const double m_eq_kg = amtcal::plant::vehicle_equivalent_mass_kg(dl) + dl.driven_wheel_inertia_kg_m2 / (r_m * r_m);
  const double engine_speed_drop_rpm = r.n1_at_trigger_rpm - n1_through_i2_rpm;
  const double n1_gain_by_reengagement_rpm =
      dl.engine.inertia_kg_m2 * engine_speed_drop_rpm * i2_i0 * i2_i0 / (r_m * r_m * m_eq_kg);
  EXPECT_LT(r.n1_at_engine_sync_rpm, n1_through_i2_rpm * 1.01 + n1_gain_by_reengagement_rpm);
  // Thesis: about 920 1/min at synchronization; tolerance 10 % (the shift speed and the car's
  // deceleration during the interruption differ slightly from the thesis's car).
  EXPECT_NEAR(r.n1_at_engine_sync_rpm, 920.0, 92.0);
  // Thesis: ~0.95 s from the trigger to engine-speed synchronization. Tolerance +-30 %: the
  // sleeve follows this TCU's default trajectory and synchronizer calibration (not the commercial
  // unit's), and the clutch re-engagement is this TCU's slip ramp.
  const double dt_s = trigger_to_engine_sync_s(r).value();
  EXPECT_GT(dt_s, 0.95 * 0.7);
  EXPECT_LT(dt_s, 0.95 * 1.3);
  // The accumulator is never the limit: well above the state machine's shift threshold.
  EXPECT_GT(r.min_accumulator_pressure_bar, 30.0);
  EXPECT_TRUE(engagement_stages_in_order(r.sync_stages));
  // The shift-quality evaluator (chapter 4) on the vehicle trace from the trigger: an upshift
  // (K = -1) whose synchronizer phases t1 + t2 + t3 = tsyn lie between trigger and engine sync.
  ASSERT_TRUE(r.criteria.has_value());
  ASSERT_TRUE(r.criteria->shift_ok) << r.criteria->failure;
  EXPECT_EQ(r.criteria->k_sign, -1);
  EXPECT_NEAR(r.criteria->tsyn_ms, r.criteria->t1_ms + r.criteria->t2_ms + r.criteria->t3_ms, 1.0);
  EXPECT_GT(r.criteria->t_begin_s, *r.trigger_s);
  EXPECT_LT(r.criteria->t_end_s, *r.engine_synchronized_s);
  std::printf(
      "trigger %.3f s at n1 %.0f 1/min, engine synchronized after %.3f s at n1 %.0f 1/min, "
      "complete after %.3f s; min accumulator %.2f bar\n",
      *r.trigger_s, r.n1_at_trigger_rpm, dt_s, r.n1_at_engine_sync_rpm, *r.synchronized_s - *r.trigger_s,
      r.min_accumulator_pressure_bar);
}

TEST(VehicleShift, SameSetupGivesTheSameRun) {
  VehicleShiftSetup s;
  s.max_ms = 300;
  TraceRecorder a({"all"}), b({"all"});
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &a);
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &b);
  EXPECT_EQ(a.csv(EvaluationSettings{}), b.csv(EvaluationSettings{}));
  // With sensor noise (same seed) and a fault the run is still reproducible bit for bit; another
  // seed gives another run.
  s.noise = true;
  s.seed = 7;
  VehicleFault f;
  f.kind = VehicleFault::Kind::CanMessageLost;
  f.can_message = 2;
  f.start_ms = 100;
  s.faults.push_back(f);
  TraceRecorder c({"all"}), d({"all"}), e({"all"});
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &c);
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &d);
  EXPECT_EQ(c.csv(EvaluationSettings{}), d.csv(EvaluationSettings{}));
  s.seed = 8;
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &e);
  EXPECT_NE(c.csv(EvaluationSettings{}), e.csv(EvaluationSettings{}));
}

TEST(VehicleShift, ShuffleAfterTheDefaultUpshiftIsMeasuredOnTheSeatAcceleration) {
  // The default 1->2 shift, 1.5 s simulated after the clutch has locked up: the first driveline
  // mode rings there (docs/SCENARIOS.md). Peak to peak is max - min of the recorded seat
  // acceleration over that window, counted here independently; the mode lies in the few-Hz band
  // of a passenger car's driveline shuffle and decays.
  VehicleShiftSetup setup = default_vehicle_shift_setup();
  setup.after_shift_ms = 1500;
  setup.max_ms = 14000;
  TraceRecorder recorder;
  const VehicleShiftResult r = run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), setup, &recorder);
  ASSERT_FALSE(r.error) << r.error->describe();
  ASSERT_TRUE(r.synchronized_s.has_value());
  ASSERT_TRUE(r.shuffle.has_value());
  const ShiftTrace& tr = recorder.shift_trace();
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.time_s[i] < *r.synchronized_s - 1e-12 || tr.time_s[i] > *r.synchronized_s + 1.5 + 1e-12) continue;
    lo = std::min(lo, tr.seat_accel_m_s2[i]);
    hi = std::max(hi, tr.seat_accel_m_s2[i]);
  }
  EXPECT_DOUBLE_EQ(r.shuffle->peak_to_peak_m_s2, hi - lo);
  EXPECT_GT(r.shuffle->window_ms, 1490.0);
  ASSERT_TRUE(r.shuffle->mode_hz.has_value());
  EXPECT_GT(*r.shuffle->mode_hz, 2.0);
  EXPECT_LT(*r.shuffle->mode_hz, 10.0);
  ASSERT_TRUE(r.shuffle->decay_ms.has_value());
  EXPECT_GT(*r.shuffle->decay_ms, 0.0);
  std::printf("shuffle: %.2f m/s^2 peak to peak, %.2f Hz, decay %.0f ms\n", r.shuffle->peak_to_peak_m_s2,
              *r.shuffle->mode_hz, *r.shuffle->decay_ms);
}
