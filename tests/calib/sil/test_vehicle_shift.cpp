// SiL run kind (b): the complete TCU step against the plant with engine, driveline and vehicle,
// CAN inputs as E2E-protected frames through the TCU's own codec.
#include <gtest/gtest.h>

#include "amtcal/calib/vehicle_shift.hpp"

using namespace amtcal::calib;

TEST(VehicleShift, CompleteTcuRunsAgainstThePlantWithValidCanFrames) {
  // Launch from standstill with 30 % pedal, 1.5 s. What holds today: the co-simulation runs
  // without a plant failure, the TCU accepts every synthesized frame (E2E profile 1, cycle times)
  // and the state machine starts the launch. What does NOT hold yet (docs/SCENARIOS.md §6): the
  // launch and the 1->2 upshift of Fig. 2.33 do not complete, because the accumulator empties
  // within about 0.55 s (the TCU's clutch position control on this plant's proportional valve),
  // after which no actuator can move.
  VehicleShiftSetup s;
  s.max_ms = 1500;
  const VehicleShiftResult r = run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s);
  ASSERT_FALSE(r.error.has_value()) << r.error->describe();
  EXPECT_EQ(r.steps, 1500);
  EXPECT_TRUE(r.can_always_valid);
  ASSERT_GE(r.shift_states.size(), 2U);
  EXPECT_EQ(r.shift_states.front(), 1);  // TorqueDown: the launch into 1st starts at once
  std::printf("states:");
  for (int x : r.shift_states) std::printf(" %d", x);
  std::printf("; min accumulator %.2f bar; final gear %d; DTCs %d\n", r.min_accumulator_pressure_bar,
              r.final_engaged_gear, r.max_dtc_count);
}

TEST(VehicleShift, SameSetupGivesTheSameRun) {
  VehicleShiftSetup s;
  s.max_ms = 300;
  TraceRecorder a({"all"}), b({"all"});
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &a);
  run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s, &b);
  EXPECT_EQ(a.csv(EvaluationSettings{}), b.csv(EvaluationSettings{}));
}
