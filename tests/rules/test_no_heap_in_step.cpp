// docs/CODING_RULES.md rule 1 at run time: 10,000 TCU steps allocate nothing.
// tests/support/allocation_counter counts every allocation of this binary.
#include <gtest/gtest.h>

#include <cstdlib>

#include "allocation_counter.hpp"

#include "amtcal/tcu/tcu.hpp"
#include "tcu_vehicle_double.hpp"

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
  // The real paths: CAN frames in and out, launch, the 1->2 and 2->3 shifts (gate change),
  // and from step 7000 a fault path (the engine ECU falls silent: timeout, DTC, limp home).
  amtcal::tcu::TcuState state{};
  amtcal::tcu::tcu_init(state);
  const amtcal::tcu::TcuCalibration cal = amtcal::tcu::default_calibration();
  amtcal::tcu::testing_support::TcuVehicleDouble car;
  car.pedal_pct = 40.0F;
  car.accel_kmh_s = 12.0F;
  float checksum = 0.0F;
  uint32_t tx_frames = 0U;
  bool shifted_into_third = false;

  amtcal::test::start_counting_allocations();
  for (int k = 0; k < 10000; ++k) {
    car.bus.engine_ecu_alive = k < 7000;
    const amtcal::tcu::TcuOutputs out = car.step(state, cal);
    checksum += out.pcv1_duty + out.pcv2_duty + out.clutch_valve_duty;
    tx_frames += out.tx_frame_count;
    shifted_into_third = shifted_into_third || (out.current_gear == amtcal::tcu::Gear::Third);
  }
  EXPECT_EQ(amtcal::test::stop_counting_allocations(), 0);
  EXPECT_EQ(state.step_count, 10000U);
  EXPECT_TRUE(shifted_into_third);  // the shift paths ran
  EXPECT_GE(state.shift_management_out.reaction.effective, amtcal::tcu::FaultReaction::LimpHome);  // the fault path ran
  EXPECT_GT(tx_frames, 0U);
  EXPECT_TRUE(checksum == checksum);  // outputs were finite and used
}
