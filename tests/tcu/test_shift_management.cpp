// The composed shift-management step on a simulated bus: healthy traffic, a lost engine
// ECU (timeout -> DTC -> limp home, reported on the bus) and a pressure loss.
#include <gtest/gtest.h>

#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/shift_management.hpp"
#include "shift_management_driver.hpp"

using namespace amtcal::tcu;
using amtcal::tcu::testing_support::SimulatedVehicle;

namespace {
struct Rig {
  ShiftManagementParams params = default_shift_management_params();
  ShiftManagementState state{};
  ShiftManagementInputs in{};
  ShiftManagementOutputs out{};
  SimulatedVehicle car;
  uint32_t ms = 0;
  uint32_t status_frames = 0;
  CanFrame last_diag{};
  Rig() { shift_management_init(state); }
  void run(uint32_t steps) {
    for (uint32_t k = 0; k < steps; ++k, ++ms) {
      car.inputs(ms, in);
      shift_management_step(state, params, in, out);
      for (uint32_t f = 0; f < out.tx_frame_count; ++f) {
        if (out.tx_frames[f].id == can_message(CanMessage::TcuStatus).can_id) ++status_frames;
        if (out.tx_frames[f].id == can_message(CanMessage::TcuDiag).can_id) last_diag = out.tx_frames[f];
      }
    }
  }
};
}  // namespace

TEST(ShiftManagement, HealthyBusDrivesTheStrategyAndSendsStatus) {
  Rig rig;
  rig.car.vehicle_speed_kmh = 20.0F;  // 2nd gear, middle mode, 30 % pedal
  rig.run(1000);
  EXPECT_TRUE(rig.out.can.engine_message_valid);
  EXPECT_TRUE(rig.out.can.pedal_message_valid);
  EXPECT_TRUE(rig.out.can.brake_message_valid);
  EXPECT_NEAR(rig.out.can.accelerator_pedal_pct, 30.0F, 0.2F);
  EXPECT_NEAR(rig.out.vehicle_speed_kmh, 21.0F, 0.1F);
  EXPECT_EQ(rig.out.driver.mode, DrivingMode::Middle);
  EXPECT_EQ(dem_confirmed_dtc_count(rig.state.dem), 0U);
  EXPECT_EQ(rig.out.reaction.effective, FaultReaction::None);
  EXPECT_EQ(rig.out.strategy.target_gear, Gear::Second) << "21 km/h is below the 2->3 line (~35 km/h at 30 %)";
  EXPECT_EQ(rig.status_frames, 100U);
  // Faster than the middle 2->3 line at 30 %: upshift requested, a power upshift.
  rig.car.vehicle_speed_kmh = 40.0F;
  rig.run(2);
  EXPECT_EQ(rig.out.strategy.target_gear, Gear::Third);
  EXPECT_EQ(rig.out.strategy.kind, ShiftKind::PowerUpshift);
}

TEST(ShiftManagement, LostEngineEcuEndsInLimpHomeReportedOnTheBus) {
  Rig rig;
  rig.car.gear = Gear::Fifth;
  rig.car.vehicle_speed_kmh = 90.0F;
  rig.car.accel_kmh_per_s = 0.0F;
  rig.run(500);
  ASSERT_EQ(rig.out.strategy.target_gear, Gear::Fifth);
  rig.car.bus.engine_ecu_alive = false;  // last frames were at ms 490; timeout 50 ms -> ms 540
  rig.run(39);                           // ms 500..538
  EXPECT_FALSE(dem_status_bit(rig.state.dem, DemEvent::CanTimeoutEms, kDtcTestFailed));
  rig.run(2);  // ms 539, 540
  EXPECT_TRUE(dem_status_bit(rig.state.dem, DemEvent::CanTimeoutEms, kDtcConfirmed));
  EXPECT_EQ(rig.out.reaction.effective, FaultReaction::LimpHome);
  EXPECT_EQ(rig.out.strategy.target_gear, Gear::Third) << "limp-home gear, 3365 1/min at 90 km/h";
  EXPECT_EQ(rig.out.strategy.kind, ShiftKind::OverrunDownshift) << "no valid torque, pedal held at 0";
  const DemFreezeFrame& ff = rig.state.dem.event[dem_index(DemEvent::CanTimeoutEms)].freeze_frame;
  EXPECT_TRUE(ff.valid);
  EXPECT_EQ(ff.current_gear, Gear::Fifth);
  EXPECT_NEAR(ff.vehicle_speed_kmh, 90.0F, 0.1F);
  rig.run(100);  // the next TCU_Diag frame
  EXPECT_FLOAT_EQ(can_decode_signal(rig.last_diag.data, rig.last_diag.dlc, can_signal(CanSignal::ActiveDtcCount)).value,
                  1.0F);
  EXPECT_FLOAT_EQ(can_decode_signal(rig.last_diag.data, rig.last_diag.dlc, can_signal(CanSignal::FaultReaction)).value,
                  4.0F);
  EXPECT_FLOAT_EQ(can_decode_signal(rig.last_diag.data, rig.last_diag.dlc, can_signal(CanSignal::WarningLamp)).value,
                  1.0F);
  // The raised DTC itself: U0100 (SAE J2012 0xC100, failure type 00) and its ISO 14229-1 status:
  // testFailed, testFailedThisOperationCycle, pending, confirmed, testFailedSinceLastClear,
  // warningIndicatorRequested = 0xAF.
  EXPECT_EQ(can_get_raw(rig.last_diag.data, rig.last_diag.dlc, can_signal(CanSignal::LatestConfirmedDtc)), 0xC10000U);
  EXPECT_EQ(can_get_raw(rig.last_diag.data, rig.last_diag.dlc, can_signal(CanSignal::LatestConfirmedDtcStatus)), 0xAFU);
  EXPECT_EQ(rig.last_diag.dlc, 8U);
}

TEST(ShiftManagement, PressureLossHoldsTheGear) {
  Rig rig;
  rig.car.vehicle_speed_kmh = 30.0F;
  rig.run(100);
  rig.car.pressure_bar = 15.0F;
  rig.car.vehicle_speed_kmh = 60.0F;  // far above the 2->3 line
  rig.run(1);
  EXPECT_FALSE(rig.out.pressure_permits_shift);
  EXPECT_EQ(rig.out.strategy.target_gear, Gear::Second);
  rig.run(300);
  EXPECT_TRUE(dem_status_bit(rig.state.dem, DemEvent::AccumulatorPressureLow, kDtcConfirmed));
  EXPECT_EQ(rig.out.strategy.target_gear, Gear::Second);
  EXPECT_FALSE(rig.out.reaction.shift_actuator_usable);
}

TEST(ShiftManagement, DefaultCalibrationIsAConstantExpression) {
  // The defaults must be constant expressions so a TcuCalibration built from them can live
  // in flash (constexpr default_calibration()) instead of being copied into RAM at start-up.
  constexpr ShiftManagementParams p = default_shift_management_params();
  constexpr GearShiftParams g = default_gear_shift_params();
  static_assert(p.dem.event[dem_index(DemEvent::CanTimeoutEms)].dtc == 0xC10000U, "U0100");
  static_assert(p.reaction.limp_home_gear == Gear::Third, "limp-home gear");
  static_assert(g.max_retries == 1U, "one retry");
  EXPECT_FLOAT_EQ(p.strategy.max_engine_speed_rpm, 6000.0F);
  EXPECT_FLOAT_EQ(p.monitors.accumulator_min_bar, 25.0F);
  EXPECT_FLOAT_EQ(g.clutch_open_mm, 8.0F);
}
