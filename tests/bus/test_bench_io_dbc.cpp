// The bench-I/O DBC (bus/amtcal_bench_io.dbc) is the source of truth: the C++ tables of
// bench_io_messages.hpp are checked against it both ways, like the TCU's DBC. Then the codec:
// every signal survives encode -> decode within half a raw step, and the receiver counts and
// ignores wrong DLCs, bad CRCs and counter jumps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "amtcal/bus/bench_io_codec.hpp"
#include "amtcal/bus/bench_io_messages.hpp"
#include "amtcal/plant/sensors.hpp"
#include "dbc_file.hpp"

namespace amtcal::bus {
namespace {

using test::attribute;
using test::Dbc;
using test::DbcMessage;

const Dbc& dbc() {
  static const Dbc d = test::parse_dbc(AMTCAL_BENCH_IO_DBC_FILE);
  return d;
}

TEST(BenchIoDbc, SameMessagesAndSignalsOnBothSides) {
  ASSERT_EQ(dbc().messages.size(), kBenchIoMessageCount);
  uint32_t total = 0;
  for (const DbcMessage& d : dbc().messages) total += static_cast<uint32_t>(d.signals.size());
  EXPECT_EQ(total, kBenchIoSignalCount);
  for (uint32_t k = 0; k < kBenchIoMessageCount; ++k) {
    const tcu::CanMessageDef& t = kBenchIoMessages[k];
    SCOPED_TRACE(t.name);
    const DbcMessage* d = nullptr;
    for (const DbcMessage& x : dbc().messages) {
      if (x.id == t.can_id) d = &x;
    }
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->name, t.name);
    EXPECT_EQ(d->dlc, t.dlc);
    EXPECT_EQ(d->sender == "TCU", t.sent_by_tcu);
    EXPECT_EQ(d->sender == "PLANT", !t.sent_by_tcu);
    EXPECT_EQ(k < kBenchIoSensorMessageCount, !t.sent_by_tcu);  // sensor frames first
    EXPECT_EQ(attribute(*d, "GenMsgCycleTime", 0), t.cycle_time_ms);
    EXPECT_EQ(t.cycle_time_ms, 1U);  // every TCU step gets fresh sensors, every plant step a command
    EXPECT_EQ(attribute(*d, "RxTimeoutMs", 0), t.rx_timeout_ms);
    EXPECT_EQ(attribute(*d, "E2E_DataID", 0), t.e2e.data_id);
    EXPECT_EQ(attribute(*d, "E2E_MaxDeltaCounterInit", 1), t.e2e.max_delta_counter_init);
    EXPECT_EQ(t.e2e.data_length_bytes, t.dlc);
    // Never an identifier of the TCU's own bus: both may share one interface (vcan0).
    for (const tcu::CanMessageDef& m : tcu::kCanMessages) EXPECT_NE(m.can_id, t.can_id);
    ASSERT_EQ(d->signals.size(), t.signal_count);
    for (uint32_t i = 0; i < t.signal_count; ++i) {
      const test::DbcSignal& ds = d->signals[i];
      const tcu::CanSignalDef& ts = kBenchIoSignals[t.first_signal + i];
      SCOPED_TRACE(ds.name);
      EXPECT_EQ(ds.name, ts.name);
      EXPECT_EQ(ds.start, ts.start_bit);
      EXPECT_EQ(ds.length, ts.length_bits);
      EXPECT_EQ(ds.motorola, ts.byte_order == tcu::CanByteOrder::Motorola);
      EXPECT_EQ(ds.is_signed, ts.is_signed);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.factor), ts.factor);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.offset), ts.offset);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.minimum), ts.minimum);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.maximum), ts.maximum);
      EXPECT_TRUE(tcu::can_signal_fits(ts, t.dlc));
    }
    // E2E profile 1 header as on the TCU bus.
    EXPECT_EQ(d->signals[0].name, d->name + "_CRC");
    EXPECT_EQ(d->signals[0].start, 0);
    EXPECT_EQ(d->signals[1].name, d->name + "_AliveCounter");
    EXPECT_EQ(d->signals[1].start, 8);
    EXPECT_EQ(d->signals[1].length, 4);
  }
}

TEST(BenchIoDbc, SignalsDoNotOverlapAndRangesAreRepresentable) {
  for (const tcu::CanMessageDef& m : kBenchIoMessages) {
    SCOPED_TRACE(m.name);
    uint64_t used = 0;
    for (uint32_t i = 0; i < m.signal_count; ++i) {
      const tcu::CanSignalDef& s = kBenchIoSignals[m.first_signal + i];
      SCOPED_TRACE(s.name);
      const uint64_t bits = ((uint64_t{1} << s.length_bits) - 1U) << s.start_bit;  // Intel only
      ASSERT_EQ(s.byte_order, tcu::CanByteOrder::Intel);
      EXPECT_EQ(used & bits, 0U);
      used |= bits;
      const double raw_max =
          s.is_signed ? std::ldexp(1.0, s.length_bits - 1) - 1.0 : std::ldexp(1.0, s.length_bits) - 1.0;
      const double raw_min = s.is_signed ? -std::ldexp(1.0, s.length_bits - 1) : 0.0;
      EXPECT_GE(s.minimum, raw_min * s.factor + s.offset - 1e-6);
      EXPECT_LE(s.maximum, raw_max * s.factor + s.offset + 1e-6);
    }
  }
}

TEST(BenchIoDbc, SensorResolutionIsAnEighthOfTheSensorNoiseOrFiner) {
  // Quantization error is uniform within +-LSB/2, RMS LSB/sqrt(12): with LSB <= noise RMS / 8 it
  // is below 1/27 of the sensor's own noise (plant::SensorNoiseParams, positions per Fig. 3.28),
  // i.e. it adds less than 0.14 % to the noise variance the TCU is designed for.
  const auto noise = plant::SensorNoiseParams::defaults();
  const std::pair<BenchIoSignal, plant::SensorChannel> map[] = {
      {BenchIoSignal::GearPosition, plant::SensorChannel::GearPosition},
      {BenchIoSignal::GatePosition, plant::SensorChannel::GatePosition},
      {BenchIoSignal::ClutchPosition, plant::SensorChannel::ClutchPosition},
      {BenchIoSignal::EngineSpeed, plant::SensorChannel::EngineSpeed},
      {BenchIoSignal::InputShaftSpeed, plant::SensorChannel::InputShaftSpeed},
      {BenchIoSignal::OutputShaftSpeed, plant::SensorChannel::OutputShaftSpeed},
      {BenchIoSignal::AccumulatorPressure, plant::SensorChannel::AccumulatorPressure},
      {BenchIoSignal::Pcv1Current, plant::SensorChannel::Pcv1Current},
      {BenchIoSignal::Pcv2Current, plant::SensorChannel::Pcv2Current},
      {BenchIoSignal::ClutchValveCurrent, plant::SensorChannel::ClutchValveCurrent},
      {BenchIoSignal::BatteryVoltage, plant::SensorChannel::BatteryVoltage},
      {BenchIoSignal::LongitudinalAccel, plant::SensorChannel::LongitudinalAccel},
  };
  for (const auto& [signal, channel] : map) {
    SCOPED_TRACE(bench_io_signal(signal).name);
    const double rms = noise[static_cast<std::size_t>(channel)].rms;
    ASSERT_GT(rms, 0.0);
    EXPECT_LE(static_cast<double>(bench_io_signal(signal).factor), rms / 8.0 * (1.0 + 1e-6));
  }
  // Against the TCU's decisions: the engaged window (1.5 mm) and the clutch-closed threshold
  // (0.3 mm) span >= 300 steps, the synchronized threshold (50 1/min) 200 steps.
  EXPECT_GE(1.5F / bench_io_signal(BenchIoSignal::GearPosition).factor, 1500.0F * 0.999F);
  EXPECT_GE(0.3F / bench_io_signal(BenchIoSignal::ClutchPosition).factor, 300.0F * 0.999F);
  EXPECT_GE(50.0F / bench_io_signal(BenchIoSignal::EngineSpeed).factor, 200.0F * 0.999F);
}

tcu::SensorInputs some_sensors() {
  return tcu::SensorInputs{29.12345F, 10.0004F, 4.2107F,  2345.67F, -123.4F, 1500.1F,
                           47.333F,   1.2345F,  -0.7771F, 0.0123F,  13.5F,   -2.468F};
}

TEST(BenchIoCodec, SensorsSurviveTheFramesWithinHalfARawStep) {
  BenchIoSender tx;
  BenchIoReceiver rx(BenchIoReceiver::Side::Tcu);
  const tcu::SensorInputs in = some_sensors();
  const auto frames = tx.sensor_frames(in);
  rx.step(frames.data(), static_cast<uint32_t>(frames.size()));
  ASSERT_TRUE(rx.all_seen());
  tcu::SensorInputs out{};
  for (uint32_t i = 0; i < kBenchIoSensorMessageCount; ++i) {
    const auto m = static_cast<BenchIoMessage>(i);
    ASSERT_TRUE(rx.accepted_this_step(m));
    decode_sensor_frame(m, rx.last_accepted(m), out);
  }
  const auto half = [](BenchIoSignal s) { return 0.5F * bench_io_signal(s).factor + 1e-5F; };
  EXPECT_NEAR(out.gear_position_mm, in.gear_position_mm, half(BenchIoSignal::GearPosition));
  EXPECT_NEAR(out.gate_position_mm, in.gate_position_mm, half(BenchIoSignal::GatePosition));
  EXPECT_NEAR(out.clutch_position_mm, in.clutch_position_mm, half(BenchIoSignal::ClutchPosition));
  EXPECT_NEAR(out.engine_speed_rpm, in.engine_speed_rpm, half(BenchIoSignal::EngineSpeed) + 1e-3F);
  EXPECT_NEAR(out.input_shaft_speed_rpm, in.input_shaft_speed_rpm, half(BenchIoSignal::InputShaftSpeed));
  EXPECT_NEAR(out.output_shaft_speed_rpm, in.output_shaft_speed_rpm, half(BenchIoSignal::OutputShaftSpeed));
  EXPECT_NEAR(out.accumulator_pressure_bar, in.accumulator_pressure_bar, half(BenchIoSignal::AccumulatorPressure));
  EXPECT_NEAR(out.pcv1_current_A, in.pcv1_current_A, half(BenchIoSignal::Pcv1Current));
  EXPECT_NEAR(out.pcv2_current_A, in.pcv2_current_A, half(BenchIoSignal::Pcv2Current));
  EXPECT_NEAR(out.clutch_valve_current_A, in.clutch_valve_current_A, half(BenchIoSignal::ClutchValveCurrent));
  EXPECT_NEAR(out.battery_voltage_V, in.battery_voltage_V, half(BenchIoSignal::BatteryVoltage));
  EXPECT_NEAR(out.longitudinal_accel_m_s2, in.longitudinal_accel_m_s2, half(BenchIoSignal::LongitudinalAccel));
}

TEST(BenchIoCodec, ActuatorCommandSurvivesTheFrames) {
  BenchIoSender tx;
  BenchIoReceiver rx(BenchIoReceiver::Side::Plant);
  tcu::TcuOutputs in = tcu::safe_outputs();
  in.pcv1_duty = 0.73456F;
  in.pcv2_duty = -1.0F;
  in.clutch_valve_duty = -0.00004F;
  in.sv1_on = true;
  in.sv2_on = false;
  in.engine_torque_request_Nm = 12.345F;
  in.torque_intervention_active = true;
  const auto frames = tx.actuator_frames(in);
  rx.step(frames.data(), static_cast<uint32_t>(frames.size()));
  ASSERT_TRUE(rx.all_seen());
  tcu::TcuOutputs out = tcu::safe_outputs();
  decode_actuator_frame(BenchIoMessage::Valves, rx.last_accepted(BenchIoMessage::Valves), out);
  decode_actuator_frame(BenchIoMessage::Engine, rx.last_accepted(BenchIoMessage::Engine), out);
  EXPECT_NEAR(out.pcv1_duty, in.pcv1_duty, 0.5e-4F + 1e-6F);
  EXPECT_FLOAT_EQ(out.pcv2_duty, -1.0F);
  EXPECT_NEAR(out.clutch_valve_duty, in.clutch_valve_duty, 0.5e-4F + 1e-6F);
  EXPECT_TRUE(out.sv1_on);
  EXPECT_FALSE(out.sv2_on);
  EXPECT_NEAR(out.engine_torque_request_Nm, in.engine_torque_request_Nm, 0.005F + 1e-5F);
  EXPECT_TRUE(out.torque_intervention_active);
}

TEST(BenchIoCodec, ReceiverCountsAndIgnoresBadFrames) {
  BenchIoSender tx;
  BenchIoReceiver rx(BenchIoReceiver::Side::Tcu);
  auto good = tx.sensor_frames(some_sensors());
  rx.step(good.data(), static_cast<uint32_t>(good.size()));
  const tcu::CanFrame first = rx.last_accepted(BenchIoMessage::Positions);

  auto next = tx.sensor_frames(tcu::SensorInputs{});
  tcu::CanFrame wrong_dlc = next[0];
  wrong_dlc.dlc = 6U;
  tcu::CanFrame bad_crc = next[0];
  bad_crc.data[3] ^= 0x10U;  // payload changed after protection
  tcu::CanFrame unknown = next[0];
  unknown.id = 0x3FFU;
  const tcu::CanFrame bad[3] = {wrong_dlc, bad_crc, unknown};
  rx.step(bad, 3U);
  EXPECT_EQ(rx.counters().wrong_dlc, 1U);
  EXPECT_EQ(rx.counters().crc_errors, 1U);
  EXPECT_FALSE(rx.accepted_this_step(BenchIoMessage::Positions));
  EXPECT_EQ(std::memcmp(rx.last_accepted(BenchIoMessage::Positions).data, first.data, 8), 0);  // held
  EXPECT_TRUE(rx.fresh(BenchIoMessage::Positions));  // within its 5 ms timeout

  // A counter jump beyond max delta: sequence error, then the next in-sequence frame is accepted.
  for (int i = 0; i < 5; ++i) tx.sensor_frames(tcu::SensorInputs{});
  auto late = tx.sensor_frames(tcu::SensorInputs{});
  rx.step(late.data(), 1U);
  EXPECT_EQ(rx.counters().sequence_errors, 1U);
  for (int i = 0; i < 4; ++i) rx.step(nullptr, 0U);
  EXPECT_FALSE(rx.fresh(BenchIoMessage::Positions));  // 5 ms without an accepted frame
  EXPECT_EQ(rx.counters().timeouts, 4U);              // all four sensor messages
  auto again = tx.sensor_frames(tcu::SensorInputs{});
  rx.step(again.data(), 1U);
  EXPECT_TRUE(rx.accepted_this_step(BenchIoMessage::Positions));
}

}  // namespace
}  // namespace amtcal::bus
