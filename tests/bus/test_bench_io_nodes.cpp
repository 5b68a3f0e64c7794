// Each node's bench-I/O side on its own, over the in-memory channel: the plant node applies
// the actuator frames it accepts, counts and ignores wrong DLCs, unknown identifiers and bad
// checksums, and de-energizes after the frames' timeout; the TCU node holds the last good
// sensors for a bad frame and hands the TCU NaN (no signal) after the timeout.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/bus/bench_io_codec.hpp"
#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/plant_node.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/plant/plant_params.hpp"

namespace amtcal::bus {
namespace {

void send(CanChannel& c, const tcu::CanFrame& f) {
  ASSERT_TRUE(c.write(from_tcu(f), std::chrono::milliseconds(0)).ok());
}

/// Drains what the node sent (sensor and ECU frames) so the queue never fills.
void drain(CanChannel& c) {
  CanWireFrame w;
  while (c.read(w, std::chrono::milliseconds(0)).ok()) {
  }
}

TEST(PlantNode, BadActuatorFramesAreCountedAndIgnored) {
  auto bus = MemoryCanChannel::make_pair(256, true);
  PlantNode plant(plant::lupo_amt_parameters(), calib::VehicleShiftSetup{});
  BenchIoSender tcu_side;
  tcu::TcuOutputs cmd = tcu::safe_outputs();
  cmd.pcv1_duty = 0.5F;
  cmd.sv1_on = true;

  // Before the TCU's first frames the plant waits.
  plant.send_frames(*bus.a);
  ASSERT_TRUE(plant.receive_and_advance(*bus.a));
  EXPECT_FALSE(plant.running());
  EXPECT_EQ(plant.advanced_ms(), 0U);
  EXPECT_EQ(plant.counters().waiting_steps, 1U);

  for (const tcu::CanFrame& f : tcu_side.actuator_frames(cmd)) send(*bus.b, f);
  ASSERT_TRUE(plant.receive_and_advance(*bus.a));
  EXPECT_TRUE(plant.running());
  EXPECT_EQ(plant.advanced_ms(), 1U);
  EXPECT_NEAR(plant.command().pcv1_duty, 0.5F, 1e-4F);
  EXPECT_TRUE(plant.command().sv1_on);

  // Bad frames, each carrying a different command: none may reach the plant.
  tcu::TcuOutputs other = cmd;
  other.pcv1_duty = -0.9F;
  other.sv1_on = false;
  const auto fresh = tcu_side.actuator_frames(other);
  tcu::CanFrame wrong_dlc = fresh[0];
  wrong_dlc.dlc = 7U;
  tcu::CanFrame bad_crc = fresh[0];
  bad_crc.data[0] ^= 0xFFU;
  tcu::CanFrame unknown = fresh[0];
  unknown.id = 0x7AFU;
  CanWireFrame fd = from_tcu(fresh[0]);
  fd.fd = true;
  for (const tcu::CanFrame& f : {wrong_dlc, bad_crc, unknown}) send(*bus.b, f);
  ASSERT_TRUE(bus.b->write(fd, std::chrono::milliseconds(0)).ok());
  drain(*bus.b);
  ASSERT_TRUE(plant.receive_and_advance(*bus.a));
  const PlantNodeCounters c = plant.counters();
  EXPECT_EQ(c.bench_rx.wrong_dlc, 1U);
  EXPECT_EQ(c.bench_rx.crc_errors, 1U);
  EXPECT_EQ(c.unknown_frames, 1U);
  EXPECT_EQ(c.rx.not_for_tcu, 1U);                      // the FD frame: the bench I/O is classic CAN
  EXPECT_NEAR(plant.command().pcv1_duty, 0.5F, 1e-4F);  // held within the 5 ms timeout
  EXPECT_TRUE(plant.command().sv1_on);
  EXPECT_EQ(c.safe_steps, 0U);
  EXPECT_EQ(plant.advanced_ms(), 2U);

  // No valid frame for the timeout: the power stage de-energizes.
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(plant.receive_and_advance(*bus.a));
  EXPECT_EQ(plant.command().pcv1_duty, 0.0F);
  EXPECT_FALSE(plant.command().sv1_on);
  EXPECT_GE(plant.counters().safe_steps, 1U);
  EXPECT_EQ(plant.counters().bench_rx.timeouts, 2U);  // Valves and Engine
  EXPECT_FALSE(plant.error().has_value());
}

TEST(TcuNode, BenchIoSensorsHeldOverABadFrameAndNaNAfterTheTimeout) {
  auto bus = MemoryCanChannel::make_pair(256, false);
  TcuNodeOptions o;
  o.bench_io = true;
  TcuNode node(o);
  BenchIoSender plant_side;
  node.step(*bus.a);  // nothing yet: the TCU waits for the bench
  EXPECT_FALSE(node.running());
  EXPECT_EQ(node.state().step_count, 0U);

  tcu::SensorInputs s{};
  s.gear_position_mm = 20.0F;
  s.engine_speed_rpm = 800.0F;
  s.accumulator_pressure_bar = 45.0F;
  s.battery_voltage_V = 13.5F;
  for (const tcu::CanFrame& f : plant_side.sensor_frames(s)) send(*bus.b, f);
  node.step(*bus.a);
  EXPECT_TRUE(node.running());
  EXPECT_EQ(node.state().step_count, 1U);
  EXPECT_NEAR(node.sensors().gear_position_mm, 20.0F, 1e-3F);
  drain(*bus.b);
  // It answered with both actuator frames besides its DBC traffic.
  EXPECT_EQ(node.counters().tx.frames_out, 2U + 2U);  // TCU_Status + TCU_Diag are due in step 0

  tcu::SensorInputs moved = s;
  moved.gear_position_mm = 30.0F;
  auto frames = plant_side.sensor_frames(moved);
  frames[0].data[4] ^= 0x01U;  // bad CRC on Positions
  frames[1].dlc = 3U;          // wrong DLC on Speeds
  for (const tcu::CanFrame& f : frames) send(*bus.b, f);
  node.step(*bus.a);
  EXPECT_EQ(node.counters().bench_rx.crc_errors, 1U);
  EXPECT_EQ(node.counters().bench_rx.wrong_dlc, 1U);
  EXPECT_NEAR(node.sensors().gear_position_mm, 20.0F, 1e-3F);  // held
  EXPECT_NEAR(node.sensors().engine_speed_rpm, 800.0F, 0.25F);

  for (int i = 0; i < 5; ++i) node.step(*bus.a);
  EXPECT_TRUE(std::isnan(node.sensors().gear_position_mm));  // no signal: the TCU's conditioning takes over
  EXPECT_TRUE(std::isnan(node.sensors().engine_speed_rpm));
  EXPECT_EQ(node.state().step_count, 7U);  // the TCU keeps running
}

}  // namespace
}  // namespace amtcal::bus
