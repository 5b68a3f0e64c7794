// docs/CODING_RULES.md rule 1 at run time for the actuator control: 10,000 complete steps
// (trajectory, ASMC with fuzzy tuner, SMPC and SMSC, clutch slip control, three current loops)
// allocate nothing, counted by tests/support/allocation_counter.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cmath>
#include <limits>

#include "allocation_counter.hpp"
#include "amtcal/tcu/actuator_control.hpp"

TEST(ActuatorNoHeap, CounterSeesAnAllocation) {
  amtcal::test::start_counting_allocations();
  int* volatile p = new int(7);
  EXPECT_EQ(amtcal::test::stop_counting_allocations(), 1);
  delete p;
}

TEST(ActuatorNoHeap, TenThousandActuatorStepsAllocateNothing) {
  using namespace amtcal::tcu;
  ActuatorControlState state{};
  actuator_control_init(state);
  const ActuatorCalibration cal = default_actuator_calibration();
  ActuatorCommand cmd{SyncMode::Shift, Gear::Second, 20.0F, ClutchMode::Slip, 4.0F, 300.0F, kDefaultDurations};
  ActuatorMeasurements m{};
  m.battery_voltage_V = 13.5F;
  float checksum = 0.0F;

  amtcal::test::start_counting_allocations();
  for (int k = 0; k < 10000; ++k) {
    // A new shift every 500 ms (Off for one step restarts the trajectory), inputs always moving.
    cmd.sync_mode = ((k % 500) == 499) ? SyncMode::Off : SyncMode::Shift;
    cmd.target_gear = ((k / 500) % 2 == 0) ? Gear::Second : Gear::First;
    m.gear_position_mm = 20.0F + 0.001F * static_cast<float>(k % 1000);
    m.clutch_position_mm = 4.0F + 0.0005F * static_cast<float>(k % 700);
    m.speed_diff_rad_s = -30.0F + 0.003F * static_cast<float>(k % 1000);
    m.clutch_slip_rpm = 250.0F + 0.01F * static_cast<float>(k % 300);
    m.pcv1_current_A = 0.7F;
    m.pcv2_current_A = 0.6F;
    m.clutch_valve_current_A = 1.0F;
    const ActuatorControlOutput out = actuator_control_step(state, cal, cmd, m);
    checksum += out.pcv1_duty + out.pcv2_duty + out.clutch_valve_duty;
  }
  EXPECT_EQ(amtcal::test::stop_counting_allocations(), 0);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(ActuatorNoHeap, NonFiniteMeasurementsNeverReachTheDuties) {
  using namespace amtcal::tcu;
  ActuatorControlState state{};
  actuator_control_init(state);
  const ActuatorCalibration cal = default_actuator_calibration();
  const ActuatorCommand cmd{SyncMode::Shift, Gear::Second, 20.0F, ClutchMode::Slip, 4.0F, 300.0F, kDefaultDurations};
  const float nan = std::nanf("");
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 300; ++k) {
    const ActuatorMeasurements m{(k % 2) ? nan : 21.0F, inf, nan, -inf, nan, inf, nan, (k % 3) ? nan : 13.5F};
    const ActuatorControlOutput out = actuator_control_step(state, cal, cmd, m);
    for (float d : {out.pcv1_duty, out.pcv2_duty, out.clutch_valve_duty}) {
      ASSERT_TRUE(std::isfinite(d));
      ASSERT_LE(std::fabs(d), 1.0F);
    }
    ASSERT_TRUE(std::isfinite(out.pcv1_current_target_A) && std::isfinite(out.pcv2_current_target_A) &&
                std::isfinite(out.clutch_valve_current_target_A));
  }
}
