// tcu_step wired end to end against the kinematic vehicle double (tests/support).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "amtcal/tcu/tcu.hpp"
#include "tcu_vehicle_double.hpp"

using namespace amtcal::tcu;
using amtcal::tcu::testing_support::TcuVehicleDouble;

namespace {

struct ShiftLog {
  std::vector<Gear> gears;    // engaged gear after each completed change
  std::vector<bool> gate_34;  // SV1 && SV2 while that gear is engaged
  std::vector<TrajectoryDurations> durations;
  std::vector<bool> from_map;
  int max_dtc = 0;
};

void run(TcuVehicleDouble& car, TcuState& st, const TcuCalibration& cal, int steps, ShiftLog& log,
         Gear stop_at = Gear::Neutral) {
  for (int k = 0; k < steps; ++k) {
    const Gear before = st.gear_shift.engaged_gear;
    const TcuOutputs out = car.step(st, cal);
    if (st.gear_shift_out.command.sleeve_trajectory_start) {
      log.durations.push_back(st.trajectory_ms);
      log.from_map.push_back(st.trajectory_from_map);
    }
    log.max_dtc = std::max(log.max_dtc, static_cast<int>(out.active_dtc_count));
    if (out.current_gear != before && out.current_gear != Gear::Neutral) {
      log.gears.push_back(out.current_gear);
      log.gate_34.push_back(out.sv1_on && out.sv2_on);
      EXPECT_EQ(car.engaged(), out.current_gear) << "TCU and double disagree at step " << car.ms;
      if (out.current_gear == stop_at) return;
    }
  }
}

}  // namespace

TEST(TcuStep, UpshiftsOneToFiveAndDownshiftsToFirstThroughBothGateChanges) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  TcuVehicleDouble car;
  car.pedal_pct = 30.0F;
  ShiftLog up;
  run(car, st, cal, 40000, up, Gear::Fifth);
  const std::vector<Gear> expected_up{Gear::First, Gear::Second, Gear::Third, Gear::Fourth, Gear::Fifth};
  ASSERT_EQ(up.gears, expected_up);
  // Table 2.1: 3rd and 4th in the 3/4 gate (SV1 and SV2 on), 1st/2nd and 5th not.
  EXPECT_EQ(up.gate_34, (std::vector<bool>{false, false, true, true, false}));
  EXPECT_EQ(up.max_dtc, 0);
  // Engine speed in 5th is n2 * 0.642, the double's wheel speed agrees with the TCU's.
  EXPECT_NEAR(car.n1_rpm, car.n2_rpm() * gear_ratio(Gear::Fifth), 1.0F);

  car.pedal_pct = 0.0F;  // coasting: overrun downshifts on the downshift lines
  ShiftLog down;
  run(car, st, cal, 40000, down, Gear::First);
  EXPECT_EQ(down.gears, (std::vector<Gear>{Gear::Fourth, Gear::Third, Gear::Second, Gear::First}));
  EXPECT_EQ(down.max_dtc, 0);
}

TEST(TcuStep, TrajectoryDurationsComeFromTheCompiledMapFor1To2AndTheDefaultOtherwise) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  TcuVehicleDouble car;
  car.pedal_pct = 30.0F;
  car.mode = DrivingMode::Sport;
  ShiftLog log;
  run(car, st, cal, 40000, log, Gear::Third);
  ASSERT_EQ(log.durations.size(), 3U);  // N->1, 1->2, 2->3
  // N -> 1 and 2 -> 3 have no map: the calibration's default trajectory (100/100/100 ms).
  EXPECT_FALSE(log.from_map[0]);
  EXPECT_FALSE(log.from_map[2]);
  EXPECT_FLOAT_EQ(log.durations[2].t1_ms, cal.actuator.trajectory.t1_ms);
  EXPECT_FLOAT_EQ(log.durations[2].t2_ms, cal.actuator.trajectory.t2_ms);
  EXPECT_FLOAT_EQ(log.durations[2].t3_ms, cal.actuator.trajectory.t3_ms);
  // 1 -> 2 power upshift in sport: tcu/maps/thesis_1_2_power_upshift.csv, 76/84/82 ms.
  EXPECT_TRUE(log.from_map[1]);
  EXPECT_FLOAT_EQ(log.durations[1].t1_ms, 76.0F);
  EXPECT_FLOAT_EQ(log.durations[1].t2_ms, 84.0F);
  EXPECT_FLOAT_EQ(log.durations[1].t3_ms, 82.0F);
}

TEST(TcuStep, WithoutMapsEveryShiftUsesTheDefaultDurations) {
  TcuState st{};
  tcu_init(st);
  TcuCalibration cal = default_calibration();
  cal.trajectory_maps = nullptr;
  cal.actuator.trajectory.t1_ms = 120.0F;
  TcuVehicleDouble car;
  car.mode = DrivingMode::Sport;
  ShiftLog log;
  run(car, st, cal, 40000, log, Gear::Second);
  ASSERT_EQ(log.durations.size(), 2U);
  EXPECT_FALSE(log.from_map[1]);
  EXPECT_FLOAT_EQ(log.durations[1].t1_ms, 120.0F);
}

TEST(TcuStep, NonFiniteSensorValuesNeverReachTheOutputs) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  TcuVehicleDouble car;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 8000; ++k) {
    TcuInputs in = car.inputs();
    float* ch = &in.sensors.gear_position_mm;
    if (k % 7 == 3) ch[k % 12] = (k % 2 == 0) ? nan : -inf;  // a different channel each time
    const TcuOutputs out = tcu_step(st, cal, in);
    car.advance(out);
    for (float x :
         {out.pcv1_duty, out.pcv2_duty, out.clutch_valve_duty, out.pcv1_current_target_A, out.pcv2_current_target_A,
          out.clutch_valve_current_target_A, out.engine_torque_request_Nm, out.clutch_target_mm}) {
      ASSERT_TRUE(std::isfinite(x)) << "step " << k;
    }
    ASSERT_LE(std::fabs(out.pcv1_duty), 1.0F);
    ASSERT_LE(std::fabs(out.clutch_valve_duty), 1.0F);
  }
  // Isolated glitches are replaced and counted but not debounced into a fault (electrical
  // profile: +10 / -2 with jumps, docs/DIAGNOSTICS.md) ...
  EXPECT_GT(st.inputs.invalid_total, 0U);
  EXPECT_EQ(st.shift_management_out.reaction.effective, FaultReaction::None);
  // ... a sustained one is: SensorSignalInvalid after 10 ms -> hold gear, outputs still finite.
  for (int k = 0; k < 30; ++k) {
    TcuInputs in = car.inputs();
    in.sensors.gear_position_mm = nan;
    const TcuOutputs out = tcu_step(st, cal, in);
    car.advance(out);
    ASSERT_TRUE(std::isfinite(out.pcv1_duty) && std::isfinite(out.pcv2_duty) && std::isfinite(out.clutch_valve_duty));
  }
  EXPECT_GE(st.shift_management_out.reaction.effective, FaultReaction::HoldGear);
}

TEST(TcuStep, BusFaultIsDiagnosedAndSent) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  TcuVehicleDouble car;
  ShiftLog log;
  run(car, st, cal, 30000, log, Gear::Second);
  ASSERT_EQ(st.gear_shift.engaged_gear, Gear::Second);
  car.bus.engine_ecu_alive = false;  // engine ECU silent: CAN timeout -> limp home
  uint32_t frames = 0U;
  TcuOutputs out{};
  for (int k = 0; k < 3000; ++k) {
    out = car.step(st, cal);
    frames += out.tx_frame_count;
  }
  EXPECT_GE(out.active_dtc_count, 1U);
  EXPECT_GE(out.fault_reaction_level, static_cast<uint8_t>(FaultReaction::LimpHome));
  EXPECT_TRUE(out.warning_lamp);
  EXPECT_GT(frames, 0U);  // TCU_Status / TCU_Diag keep going out
}

TEST(TcuStep, DefaultCalibrationIsAConstantExpressionWithTheCompiledMaps) {
  // In flash on target: the whole calibration, including the pointer to the compiled maps.
  constexpr TcuCalibration kCal = default_calibration();
  static_assert(kCal.trajectory_maps == &kCompiledTrajectoryMaps, "default maps are the compiled ones");
  EXPECT_EQ(kCal.trajectory_maps, &compiled_trajectory_maps());
  EXPECT_GE(compiled_trajectory_maps().count, 1U);  // tcu/maps/thesis_1_2_power_upshift.csv
}

TEST(TcuStep, SleeveModesOfAShiftAreOffHoldShiftOffAndTheTrajectoryRestarts) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  TcuVehicleDouble car;
  ShiftLog log;
  run(car, st, cal, 30000, log, Gear::First);
  ASSERT_EQ(st.gear_shift.engaged_gear, Gear::First);
  // Until 1->2: the launch's slip phase takes ~5.6 s in the double with the clutch gains that
  // keep the real plant's closed-centre valve out of its limit cycle (actuator_calibration.hpp).
  for (int k = 0; k < 10000 && st.actuator_command.sync_mode == SyncMode::Off; ++k) (void)car.step(st, cal);
  std::vector<SyncMode> modes{SyncMode::Off};
  std::vector<uint32_t> elapsed_at_shift_entry;
  for (int k = 0; k < 3000 && st.gear_shift.engaged_gear != Gear::Second; ++k) {
    const SyncMode before = modes.back();
    (void)car.step(st, cal);
    if (st.actuator_command.sync_mode != before) {
      modes.push_back(st.actuator_command.sync_mode);
      if (st.actuator_command.sync_mode == SyncMode::Shift)
        elapsed_at_shift_entry.push_back(st.actuator.trajectory.elapsed_ms);
    }
  }
  for (int k = 0; k < 50; ++k) (void)car.step(st, cal);
  if (st.actuator_command.sync_mode != modes.back()) modes.push_back(st.actuator_command.sync_mode);
  // Hold at neutral while the sleeve comes out, Shift into 2nd (a mode change: the actuator
  // starts the trajectory at its first step), Off once engaged (the detent holds the gear).
  EXPECT_EQ(modes, (std::vector<SyncMode>{SyncMode::Off, SyncMode::Hold, SyncMode::Shift, SyncMode::Off}));
  ASSERT_EQ(elapsed_at_shift_entry.size(), 1U);
  EXPECT_LE(elapsed_at_shift_entry[0], 1U);
  EXPECT_EQ(car.engaged(), Gear::Second);
}

TEST(TcuStep, BlockedSynchronizerRetriesOnceThenReturnsToThePreviousGear) {
  TcuState st{};
  tcu_init(st);
  const TcuCalibration cal = default_calibration();
  TcuVehicleDouble car;
  ShiftLog log;
  run(car, st, cal, 30000, log, Gear::Second);
  ASSERT_EQ(st.gear_shift.engaged_gear, Gear::Second);
  car.blocked[static_cast<uint32_t>(Gear::Third)] = true;  // 3rd's synchronizer never lets the sleeve through
  int synchronize_entries = 0;
  int timeouts = 0;
  bool left_second = false;
  ShiftState previous = st.gear_shift.state;
  for (int k = 0; k < 20000 && !(left_second && st.gear_shift.state == ShiftState::Idle); ++k) {
    const TcuOutputs out = car.step(st, cal);
    left_second = left_second || (st.gear_shift.engaged_gear == Gear::Neutral);
    timeouts += st.gear_shift_out.shift_timed_out ? 1 : 0;
    if (st.gear_shift.state == ShiftState::Synchronize && previous != ShiftState::Synchronize) ++synchronize_entries;
    previous = st.gear_shift.state;
    ASSERT_NE(out.current_gear, Gear::Third);
  }
  // Table: Synchronize timeout -> HandleTimeout: one retry into 3rd (max_retries = 1), then
  // back into the gear the shift came from; the sleeve really is in 2nd again.
  EXPECT_TRUE(left_second);
  EXPECT_EQ(timeouts, 2);
  EXPECT_EQ(synchronize_entries, 3);  // 3rd, 3rd again, 2nd
  EXPECT_EQ(st.gear_shift.state, ShiftState::Idle);
  EXPECT_EQ(st.gear_shift.engaged_gear, Gear::Second);
  EXPECT_EQ(car.engaged(), Gear::Second);
  // The ShiftTimeout monitor saw it: the reaction ladder has started (docs/DIAGNOSTICS.md).
  EXPECT_GE(st.shift_management_out.reaction.requested, FaultReaction::RetryShift);
}
