// The TCU node's logic without a clock: steps over the in-memory bus against the simulated
// ECUs, the DBC traffic both ways, bad frames counted; timing statistics; deadline-miss
// bookkeeping of the periodic timer.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/periodic_timer.hpp"
#include "amtcal/bus/remote_ecu_simulator.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/tcu/can_messages.hpp"

namespace amtcal::bus {
namespace {

TEST(SampleStats, NearestRankPercentilesMaxAndMean) {
  SampleStats s;
  EXPECT_EQ(s.max(), 0.0);
  EXPECT_EQ(s.percentile(99.9), 0.0);
  for (int i = 1000; i >= 1; --i) s.add(i);  // unsorted input
  EXPECT_EQ(s.count(), 1000U);
  EXPECT_EQ(s.max(), 1000.0);
  EXPECT_EQ(s.mean(), 500.5);
  EXPECT_EQ(s.percentile(50.0), 500.0);    // ceil(0.5 * 1000) = 500th
  EXPECT_EQ(s.percentile(99.9), 999.0);    // ceil(0.999 * 1000) = 999th
  EXPECT_EQ(s.percentile(99.95), 1000.0);  // ceil(999.5) = 1000th
  EXPECT_EQ(s.percentile(0.0), 1.0);
}

TEST(PeriodicTimer, AnOverrunIsOneDeadlineMissAndSkipsTheMissedReleases) {
  PeriodicTimer t(1000000);  // 1 ms
  t.start();
  // Work that takes at least 3.5 periods: releases 1, 2, 3 pass during it.
  std::this_thread::sleep_for(std::chrono::microseconds(3500));
  EXPECT_FALSE(t.wait_next());
  EXPECT_EQ(t.deadline_misses(), 1U);
  EXPECT_GE(t.skipped_releases(), 3U);
  EXPECT_EQ(t.cycles(), 1U);
  EXPECT_EQ(t.latency_us().count(), 1U);
  EXPECT_EQ(t.period_error_us().count(), 0U);  // needs two wake-ups
  EXPECT_GE(t.latency_us().max(), 0.0);        // never woken before its release
}

struct NodeOnMemoryBus {
  MemoryCanChannel::Pair bus = MemoryCanChannel::make_pair(256, false);
  TcuNode node;
  RemoteEcuSimulator ecus;
  void run_ms(int ms) {
    for (int i = 0; i < ms; ++i) {
      ecus.step_1ms(*bus.b);
      node.step(*bus.a);
    }
  }
};

TEST(TcuNode, ReceivesTheEcusAndSendsStatusAndDiagAtTheirDbcCycles) {
  NodeOnMemoryBus t;
  t.run_ms(100);
  t.ecus.step_1ms(*t.bus.b);  // collects the last step's frames
  const tcu::CanRxState& rx = t.node.can_rx();
  EXPECT_TRUE(rx.can.engine_message_valid);
  EXPECT_TRUE(rx.can.pedal_message_valid);
  EXPECT_TRUE(rx.can.brake_message_valid);
  EXPECT_TRUE(rx.driver_message_valid);
  EXPECT_FLOAT_EQ(rx.can.engine_speed_rpm, 1500.0F);
  EXPECT_NEAR(rx.can.accelerator_pedal_pct, 30.0F, 0.4F);  // 0.4 %/bit
  EXPECT_EQ(rx.driver.lever, tcu::SelectorLever::Drive);
  EXPECT_EQ(rx.unknown_frames, 0U);
  // ECU milliseconds 0..100 (101 steps): EMS_Engine and EMS_Pedal at 0, 10, .., 100 (11 each),
  // ESC_Wheels and SCU_Driver at 0, 20, .., 100 (6 each); the node read those of ms 0..99.
  EXPECT_EQ(t.ecus.frames_sent(), 11U + 11U + 6U + 6U);
  EXPECT_EQ(t.node.counters().rx.frames_in, 30U);
  // TCU_Status every 10 ms and TCU_Diag every 100 ms, both due in the first step.
  EXPECT_EQ(t.ecus.tcu_status_frames(), 10U);
  EXPECT_EQ(t.ecus.tcu_diag_frames(), 1U);
  EXPECT_EQ(t.node.counters().tx.frames_out, 11U);
  EXPECT_EQ(t.node.state().step_count, 100U);
  // The last TCU_Status is E2E protected and carries the step's gear.
  const tcu::CanFrame& st = t.ecus.last_tcu_status();
  const auto& def = tcu::can_message(tcu::CanMessage::TcuStatus);
  EXPECT_EQ(st.id, def.can_id);
  EXPECT_EQ(tcu::e2e_p01_crc(def.e2e.data_id, st.data, st.dlc), st.data[0]);
  const auto gear = tcu::can_decode_signal(st.data, st.dlc, tcu::can_signal(tcu::CanSignal::CurrentGear));
  EXPECT_EQ(gear.value, static_cast<float>(t.node.outputs().current_gear));
}

TEST(TcuNode, BadFramesOnTheBusAreCountedAndTheNodeKeepsRunning) {
  NodeOnMemoryBus t;
  t.run_ms(10);
  CanWireFrame unknown = from_tcu(tcu::can_frame_for(tcu::CanMessage::EmsEngine));
  unknown.can_id = 0x7FFU;
  CanWireFrame short_dlc = from_tcu(tcu::can_frame_for(tcu::CanMessage::EmsEngine));
  short_dlc.len = 3;
  CanWireFrame fd = short_dlc;
  fd.fd = true;
  auto fd_bus = MemoryCanChannel::make_pair(16, true);  // only an FD channel can carry the FD frame
  ASSERT_TRUE(t.bus.b->write(unknown, std::chrono::milliseconds(0)).ok());
  ASSERT_TRUE(t.bus.b->write(short_dlc, std::chrono::milliseconds(0)).ok());
  t.run_ms(1);
  EXPECT_EQ(t.node.can_rx().unknown_frames, 1U);
  EXPECT_GE(t.node.can_rx().message[0].crc_errors, 1U);
  t.run_ms(30);
  EXPECT_TRUE(t.node.can_rx().can.engine_message_valid);  // good frames are taken again
  EXPECT_FLOAT_EQ(t.node.can_rx().can.engine_speed_rpm, 1500.0F);
  ASSERT_TRUE(fd_bus.b->write(fd, std::chrono::milliseconds(0)).ok());
  t.node.step(*fd_bus.a);
  EXPECT_EQ(t.node.counters().rx.not_for_tcu, 1U);
}

}  // namespace
}  // namespace amtcal::bus
