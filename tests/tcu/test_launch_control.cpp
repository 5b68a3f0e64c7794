// Launch and creep: the phase table of launch_control.hpp, row by row, and a launch from
// standstill through tcu_step against the vehicle double.
#include <gtest/gtest.h>

#include "amtcal/tcu/launch_control.hpp"
#include "amtcal/tcu/tcu.hpp"
#include "tcu_vehicle_double.hpp"

using namespace amtcal::tcu;

namespace {
struct LaunchRow {
  const char* what;
  LaunchPhase before;
  LaunchInputs in;
  LaunchPhase after;
  ClutchMode clutch;
};
}  // namespace

TEST(Launch, PhaseTable) {
  const LaunchParams p = default_launch_params();
  // enabled, v_kmh, pedal, brake, n_e, n1
  const LaunchRow rows[] = {
      {"disabled",
       LaunchPhase::Creep,
       {false, 0.0F, 0.0F, false, 800.0F, 0.0F},
       LaunchPhase::Inactive,
       ClutchMode::Off},
      {"standstill, brake",
       LaunchPhase::Inactive,
       {true, 0.0F, 0.0F, true, 800.0F, 0.0F},
       LaunchPhase::Stop,
       ClutchMode::Position},
      {"brake released",
       LaunchPhase::Stop,
       {true, 0.0F, 0.0F, false, 800.0F, 0.0F},
       LaunchPhase::Creep,
       ClutchMode::Slip},
      {"pedal", LaunchPhase::Creep, {true, 2.0F, 40.0F, false, 1500.0F, 200.0F}, LaunchPhase::Launch, ClutchMode::Slip},
      {"brake while creeping",
       LaunchPhase::Creep,
       {true, 2.0F, 0.0F, true, 800.0F, 300.0F},
       LaunchPhase::Stop,
       ClutchMode::Position},
      {"too fast to arm",
       LaunchPhase::Inactive,
       {true, 20.0F, 40.0F, false, 2000.0F, 2000.0F},
       LaunchPhase::Inactive,
       ClutchMode::Off},
      {"launch continues above the arming speed",
       LaunchPhase::Launch,
       {true, 12.0F, 40.0F, false, 1900.0F, 1300.0F},
       LaunchPhase::Launch,
       ClutchMode::Slip},
      {"engine about to stall",
       LaunchPhase::Creep,
       {true, 1.0F, 0.0F, false, 500.0F, 100.0F},
       LaunchPhase::Stop,
       ClutchMode::Position},
      {"closed stays closed while driving",
       LaunchPhase::Closed,
       {true, 5.0F, 30.0F, false, 1500.0F, 1500.0F},
       LaunchPhase::Closed,
       ClutchMode::Position},
      {"closed, slow, brake: stop",
       LaunchPhase::Closed,
       {true, 3.0F, 0.0F, true, 800.0F, 330.0F},
       LaunchPhase::Stop,
       ClutchMode::Position},
  };
  for (const LaunchRow& r : rows) {
    LaunchState s{r.before, 0U};
    const LaunchOutput o = launch_step(s, p, r.in);
    EXPECT_EQ(o.phase, r.after) << r.what;
    EXPECT_EQ(o.clutch_mode, r.clutch) << r.what;
    EXPECT_EQ(o.active, r.after != LaunchPhase::Inactive) << r.what;
  }
}

TEST(Launch, SlipTargetsAreAgainstEngineSpeed) {
  const LaunchParams p = default_launch_params();
  LaunchState s{LaunchPhase::Creep, 0U};
  // Launch at 60 % pedal: n_e held at 2200 1/min, slip target = 2200 - n1.
  LaunchOutput o = launch_step(s, p, LaunchInputs{true, 2.0F, 60.0F, false, 2100.0F, 700.0F});
  EXPECT_FLOAT_EQ(o.clutch_slip_target_rpm, 2200.0F - 700.0F);
  EXPECT_FLOAT_EQ(o.clutch_target_mm, p.kiss_point_mm);
  // Creep: the input shaft towards 450 1/min, slip target = n_e - 450.
  s = LaunchState{LaunchPhase::Stop, 0U};
  o = launch_step(s, p, LaunchInputs{true, 0.0F, 0.0F, false, 800.0F, 0.0F});
  EXPECT_FLOAT_EQ(o.clutch_slip_target_rpm, 800.0F - 450.0F);
  // Lock-up after lockup_ms below lockup_slip_rpm.
  s = LaunchState{LaunchPhase::Launch, 0U};
  for (uint16_t k = 0U; k < p.lockup_ms; ++k) {
    o = launch_step(s, p, LaunchInputs{true, 20.0F, 40.0F, false, 1800.0F, 1790.0F});
  }
  EXPECT_EQ(o.phase, LaunchPhase::Closed);
  EXPECT_FLOAT_EQ(o.clutch_target_mm, 0.0F);
}

TEST(Launch, StopCreepAndLaunchFromStandstillThroughTcuStep) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  amtcal::tcu::testing_support::TcuVehicleDouble car;
  car.pedal_pct = 0.0F;
  car.brake = true;
  for (int k = 0; k < 3000; ++k) (void)car.step(st, cal);
  // 1st engaged at standstill, clutch held open on the brake, engine idling.
  EXPECT_EQ(st.gear_shift.engaged_gear, Gear::First);
  EXPECT_EQ(st.launch.phase, LaunchPhase::Stop);
  EXPECT_GT(car.clutch_mm, cal.gear_shift.clutch_open_mm - 1.0F);
  EXPECT_FLOAT_EQ(car.v_kmh, 0.0F);
  // Brake released: the car creeps, the clutch slips, the engine keeps running.
  car.brake = false;
  for (int k = 0; k < 3000; ++k) (void)car.step(st, cal);
  EXPECT_EQ(st.launch.phase, LaunchPhase::Creep);
  EXPECT_GT(car.v_kmh, 0.5F);
  EXPECT_LT(car.v_kmh, cal.launch.launch_max_speed_kmh);
  EXPECT_GT(car.n_e_rpm, cal.launch.min_engine_speed_rpm);
  // Brake again: stop.
  car.brake = true;
  for (int k = 0; k < 2000; ++k) (void)car.step(st, cal);
  EXPECT_EQ(st.launch.phase, LaunchPhase::Stop);
  EXPECT_FLOAT_EQ(car.v_kmh, 0.0F);
  // Pedal: launch with slip, then lock-up.
  car.brake = false;
  car.pedal_pct = 40.0F;
  bool slipped = false;
  for (int k = 0; k < 6000 && st.launch.phase != LaunchPhase::Closed; ++k) {
    (void)car.step(st, cal);
    slipped =
        slipped || (st.launch.phase == LaunchPhase::Launch && st.actuator_command.clutch_mode == ClutchMode::Slip);
  }
  EXPECT_TRUE(slipped);
  EXPECT_EQ(st.launch.phase, LaunchPhase::Closed);
  EXPECT_GT(car.v_kmh, 3.0F);
}

TEST(Launch, ReverseIsEngagedInItsGateAndCreepsAfterTheBrake) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  amtcal::tcu::testing_support::TcuVehicleDouble car;
  car.lever = SelectorLever::Reverse;
  car.pedal_pct = 0.0F;
  car.brake = true;
  TcuOutputs out{};
  for (int k = 0; k < 3000; ++k) out = car.step(st, cal);
  EXPECT_EQ(out.current_gear, Gear::Reverse);
  EXPECT_EQ(car.engaged(), Gear::Reverse);
  EXPECT_TRUE(out.sv1_on);  // Table 2.1: R = SV1 on, SV2 off
  EXPECT_FALSE(out.sv2_on);
  EXPECT_EQ(st.launch.phase, LaunchPhase::Stop);
  car.brake = false;
  for (int k = 0; k < 2000; ++k) out = car.step(st, cal);
  EXPECT_EQ(st.launch.phase, LaunchPhase::Creep);
  EXPECT_EQ(st.actuator_command.clutch_mode, ClutchMode::Slip);
  EXPECT_GT(car.v_kmh, 0.5F);
}
