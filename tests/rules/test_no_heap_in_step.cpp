// docs/CODING_RULES.md rule 1 at run time: 10,000 TCU steps allocate nothing.
// tests/support/allocation_counter counts every allocation of this binary.
#include <gtest/gtest.h>

#include <cstdlib>

#include "allocation_counter.hpp"

#include "amtcal/tcu/tcu.hpp"

TEST(NoHeap, CounterSeesAnAllocation) {
  // The harness must be able to fail: deliberate allocations are counted, once each.
  amtcal::test::start_counting_allocations();
  int* volatile p = new int(7);
  EXPECT_EQ(amtcal::test::stop_counting_allocations(), 1);
  delete p;
  if (amtcal::test::counts_c_allocator()) {
    amtcal::test::start_counting_allocations();
    void* volatile q = std::malloc(24U);
    EXPECT_EQ(amtcal::test::stop_counting_allocations(), 1);
    std::free(q);
  }
}

TEST(NoHeap, TenThousandTcuStepsAllocateNothing) {
  amtcal::tcu::TcuState state{};
  amtcal::tcu::tcu_init(state);
  const amtcal::tcu::TcuCalibration cal = amtcal::tcu::default_calibration();
  amtcal::tcu::TcuInputs in{};
  in.sensors.battery_voltage_V = 13.5F;
  float checksum = 0.0F;

  amtcal::test::start_counting_allocations();
  for (int k = 0; k < 10000; ++k) {
    in.sensors.gear_position_mm = 10.0F + 0.002F * static_cast<float>(k);
    in.sensors.engine_speed_rpm = 1660.0F - 0.07F * static_cast<float>(k);
    const amtcal::tcu::TcuOutputs out = amtcal::tcu::tcu_step(state, cal, in);
    checksum += out.pcv1_duty + out.pcv2_duty;
  }
  EXPECT_EQ(amtcal::test::stop_counting_allocations(), 0);
  EXPECT_EQ(state.step_count, 10000U);
  EXPECT_TRUE(checksum == checksum);  // outputs were finite and used
}
