// LCM telemetry: in-process publish/subscribe (memq://), a log written through file:// and
// read back, and the log -> CSV trace conversion against the in-process evaluator.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal/bus/lcm_log_trace.hpp"
#include "amtcal/bus/lcm_publisher.hpp"
#include "amtcal/bus/telemetry_messages.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "criteria_equality.hpp"
#include "lcm_test_messages.hpp"
#include "scratch_dir.hpp"
#include "shift_trace_builder.hpp"

namespace amtcal {
namespace {

namespace fs = std::filesystem;

void expect_plant_equal(const plant::PlantOutputs& a, const plant::PlantOutputs& b) {
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.accumulator_pressure_bar, b.accumulator_pressure_bar);
  EXPECT_EQ(a.pump_on, b.pump_on);
  EXPECT_EQ(a.pcv1_current_A, b.pcv1_current_A);
  EXPECT_EQ(a.pcv2_current_A, b.pcv2_current_A);
  EXPECT_EQ(a.clutch_valve_current_A, b.clutch_valve_current_A);
  EXPECT_EQ(a.pcv1_pressure_bar, b.pcv1_pressure_bar);
  EXPECT_EQ(a.pcv2_pressure_bar, b.pcv2_pressure_bar);
  EXPECT_EQ(a.clutch_pressure_bar, b.clutch_pressure_bar);
  EXPECT_EQ(a.gear_position_mm, b.gear_position_mm);
  EXPECT_EQ(a.gate_position_mm, b.gate_position_mm);
  EXPECT_EQ(a.shift_force_N, b.shift_force_N);
  EXPECT_EQ(a.engaged_gear, b.engaged_gear);
  EXPECT_EQ(a.active_sync_stage, b.active_sync_stage);
  EXPECT_EQ(a.sync_speed_difference_rad_s, b.sync_speed_difference_rad_s);
  EXPECT_EQ(a.sync_friction_torque_Nm, b.sync_friction_torque_Nm);
  EXPECT_EQ(a.clutch_position_mm, b.clutch_position_mm);
  EXPECT_EQ(a.clutch_capacity_Nm, b.clutch_capacity_Nm);
  EXPECT_EQ(a.clutch_slipping, b.clutch_slipping);
  EXPECT_EQ(a.engine_speed_rpm, b.engine_speed_rpm);
  EXPECT_EQ(a.engine_torque_Nm, b.engine_torque_Nm);
  EXPECT_EQ(a.input_shaft_speed_rpm, b.input_shaft_speed_rpm);
  EXPECT_EQ(a.output_shaft_speed_rpm, b.output_shaft_speed_rpm);
  EXPECT_EQ(a.wheel_speed_rpm, b.wheel_speed_rpm);
  EXPECT_EQ(a.vehicle_speed_m_s, b.vehicle_speed_m_s);
  EXPECT_EQ(a.vehicle_accel_m_s2, b.vehicle_accel_m_s2);
  EXPECT_EQ(a.seat_accel_m_s2, b.seat_accel_m_s2);
}

using test::ScratchDir;

template <typename Message>
std::vector<uint8_t> encoded(const Message& m) {
  std::vector<uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

class PlantStateSink {
 public:
  void on_message(const lcm::ReceiveBuffer*, const std::string& channel, const amtcal_lcm::plant_state* m) {
    channels.push_back(channel);
    received.push_back(*m);
  }
  std::vector<std::string> channels;
  std::vector<amtcal_lcm::plant_state> received;
};

TEST(LcmTelemetry, MemqPublishSubscribeDeliversEveryFieldUnchanged) {
  bus::LcmPublisher publisher("memq://");
  PlantStateSink sink;
  publisher.lcm().subscribe(bus::kPlantStateChannel, &PlantStateSink::on_message, &sink);
  const plant::PlantOutputs sent = test::distinct_plant_outputs(1.25);
  ASSERT_TRUE(publisher.publish(bus::to_lcm(sent)));
  ASSERT_TRUE(publisher.publish(bus::to_lcm(test::distinct_plant_outputs(1.5))));
  // memq delivers on handle(), one message per call.
  EXPECT_EQ(publisher.lcm().handleTimeout(0), 1);
  EXPECT_EQ(publisher.lcm().handleTimeout(0), 1);
  EXPECT_EQ(publisher.lcm().handleTimeout(0), 0);  // nothing left: timeout
  ASSERT_EQ(sink.received.size(), 2U);
  EXPECT_EQ(sink.channels[0], "AMTCAL_PLANT_STATE");
  EXPECT_GT(sink.received[0].utime, 0);  // stamped by the publisher
  expect_plant_equal(bus::from_lcm(sink.received[0]), sent);
  EXPECT_EQ(sink.received[1].time_s, 1.5);
  EXPECT_EQ(publisher.failures(), 0U);
}

TEST(LcmTelemetry, PublisherRefusesAnEmptyUrlInsteadOfFallingBackToMulticast) {
  EXPECT_THROW(bus::LcmPublisher(""), std::invalid_argument);
  EXPECT_THROW(bus::LcmPublisher("nosuchprovider://x"), std::runtime_error);
}

TEST(LcmTelemetry, TcuStateCarriesOutputsConditionedSensorsAndShiftChannels) {
  tcu::TcuOutputs o = tcu::safe_outputs();
  o.pcv1_duty = 0.25F;
  o.pcv2_duty = -0.5F;
  o.clutch_valve_duty = 0.125F;
  o.pcv1_current_target_A = 0.75F;
  o.sv2_on = true;
  o.engine_torque_request_Nm = 42.5F;
  o.torque_intervention_active = true;
  o.current_gear = tcu::Gear::First;
  o.target_gear = tcu::Gear::Second;
  o.shift_state = 200U;
  o.active_dtc_count = 3U;
  o.clutch_target_mm = 6.5F;
  o.fault_reaction_level = 2U;
  o.warning_lamp = true;
  tcu::TcuState s{};
  s.step_count = 123456U;
  s.conditioned.gear_position_mm = 21.5F;
  s.conditioned.engine_speed_rpm = 1650.0F;
  const amtcal_lcm::tcu_state m = bus::to_lcm(o, s, bus::TcuShiftTelemetry{true, 22.75}, 123.456);
  EXPECT_EQ(m.time_s, 123.456);
  EXPECT_EQ(m.step_count, 123456);
  EXPECT_EQ(m.pcv1_duty, 0.25F);
  EXPECT_EQ(m.pcv2_duty, -0.5F);
  EXPECT_EQ(m.clutch_valve_duty, 0.125F);
  EXPECT_EQ(m.pcv1_current_target_A, 0.75F);
  EXPECT_FALSE(m.sv1_on);
  EXPECT_TRUE(m.sv2_on);
  EXPECT_EQ(m.engine_torque_request_Nm, 42.5F);
  EXPECT_TRUE(m.torque_intervention_active);
  EXPECT_EQ(m.current_gear, 1);
  EXPECT_EQ(m.target_gear, 2);
  EXPECT_EQ(m.shift_state, 200);  // uint8 ids above 127 survive (int16 field)
  EXPECT_EQ(m.active_dtc_count, 3);
  EXPECT_EQ(m.clutch_target_mm, 6.5F);
  EXPECT_EQ(m.fault_reaction_level, 2);
  EXPECT_TRUE(m.warning_lamp);
  EXPECT_EQ(m.gear_position_mm, 21.5F);
  EXPECT_EQ(m.engine_speed_rpm, 1650.0F);
  EXPECT_TRUE(m.sync_request);
  EXPECT_TRUE(m.gear_position_ref_valid);
  EXPECT_EQ(m.gear_position_ref_mm, 22.75);
  EXPECT_FALSE(bus::to_lcm(o, s, bus::TcuShiftTelemetry{}, 0.0).gear_position_ref_valid);
}

TEST(LcmTelemetry, ShiftQualityConvertsBothWaysIncludingUnknownCriteria) {
  const test::SyntheticShift shape{};
  calib::ShiftCriteria c = calib::evaluate_shift(shape.build(), test::SyntheticShift::settings());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  test::expect_identical_criteria(bus::from_lcm(bus::to_lcm(c)), c);
  c.wear_J.reset();
  c.e_nrms_pct.reset();
  c.e_max_mm.reset();
  c.e_rms_mm.reset();
  c.shift_ok = false;
  c.failure = "never synchronized";
  const calib::ShiftCriteria back = bus::from_lcm(bus::to_lcm(c));
  EXPECT_FALSE(back.wear_J.has_value());
  EXPECT_FALSE(back.e_rms_mm.has_value());
  test::expect_identical_criteria(back, c);
}

TEST(LcmTelemetry, EveryTypeSurvivesEncodeLogDecodeUnchanged) {
  const ScratchDir scratch("file_roundtrip");
  const fs::path log = scratch / "telemetry.lcmlog";
  amtcal_lcm::plant_state plant = bus::to_lcm(test::distinct_plant_outputs(2.0));
  plant.utime = 1000001;
  tcu::TcuState s{};
  s.step_count = 77U;
  amtcal_lcm::tcu_state tcu = bus::to_lcm(tcu::safe_outputs(), s, bus::TcuShiftTelemetry{true, 21.0}, 0.077);
  tcu.utime = 1000002;
  amtcal_lcm::shift_event event{};
  event.utime = 1000003;
  event.time_s = 0.5;
  event.event = amtcal_lcm::shift_event::SYNCHRONIZED;
  event.from_gear = 1;
  event.to_gear = 2;
  event.shift_kind = 1;
  event.shift_state = 9;
  calib::ShiftCriteria criteria =
      calib::evaluate_shift(test::SyntheticShift{}.build(), test::SyntheticShift::settings());
  amtcal_lcm::shift_quality quality = bus::to_lcm(criteria);
  quality.utime = 1000004;
  {
    bus::LcmPublisher publisher("file://" + log.string() + "?mode=w");
    ASSERT_TRUE(publisher.publish(plant));
    ASSERT_TRUE(publisher.publish(tcu));
    ASSERT_TRUE(publisher.publish(event));
    ASSERT_TRUE(publisher.publish(quality));
  }  // closes the log

  lcm::LogFile in(log.string(), "r");
  ASSERT_TRUE(in.good());
  const std::vector<std::string> expected_channels{"AMTCAL_PLANT_STATE", "AMTCAL_TCU_STATE", "AMTCAL_SHIFT_EVENT",
                                                   "AMTCAL_SHIFT_QUALITY"};
  const std::vector<std::vector<uint8_t>> expected_bytes{encoded(plant), encoded(tcu), encoded(event),
                                                         encoded(quality)};
  for (std::size_t i = 0; i < expected_channels.size(); ++i) {
    const lcm::LogEvent* e = in.readNextEvent();
    ASSERT_NE(e, nullptr) << "event " << i;
    EXPECT_EQ(e->channel, expected_channels[i]);
    const auto* data = static_cast<const uint8_t*>(e->data);
    EXPECT_EQ(std::vector<uint8_t>(data, data + e->datalen), expected_bytes[i]) << expected_channels[i];
    if (i == 0) {
      amtcal_lcm::plant_state back;
      ASSERT_GT(back.decode(e->data, 0, e->datalen), 0);
      expect_plant_equal(bus::from_lcm(back), bus::from_lcm(plant));
    }
    if (i == 3) {
      amtcal_lcm::shift_quality back;
      ASSERT_GT(back.decode(e->data, 0, e->datalen), 0);
      test::expect_identical_criteria(bus::from_lcm(back), criteria);
    }
  }
  EXPECT_EQ(in.readNextEvent(), nullptr);
}

/// Logs the synthetic shift as one plant_state and one tcu_state per sample.
void log_synthetic_shift(const test::SyntheticShift& shape, const fs::path& log) {
  const calib::ShiftTrace tr = shape.build();
  bus::LcmPublisher publisher("file://" + log.string() + "?mode=w");
  for (std::size_t i = 0; i < tr.size(); ++i) {
    plant::PlantOutputs p = test::distinct_plant_outputs(tr.time_s[i]);
    p.gear_position_mm = tr.gear_position_mm[i];
    p.sync_speed_difference_rad_s = tr.sync_speed_difference_rad_s[i];
    p.seat_accel_m_s2 = tr.seat_accel_m_s2[i];
    p.sync_friction_torque_Nm = tr.sync_friction_torque_Nm[i];
    p.engine_speed_rpm = tr.engine_speed_rpm[i];
    p.input_shaft_speed_rpm = tr.input_shaft_speed_rpm[i];
    ASSERT_TRUE(publisher.publish(bus::to_lcm(p)));
    tcu::TcuState s{};
    s.step_count = static_cast<uint32_t>(i);
    const bus::TcuShiftTelemetry shift{tr.sync_request[i] >= 0.5, tr.gear_position_ref_mm[i]};
    ASSERT_TRUE(publisher.publish(bus::to_lcm(tcu::safe_outputs(), s, shift, tr.time_s[i])));
  }
}

test::SyntheticShift shift_with_bursts() {
  test::SyntheticShift shape;
  shape.dt_s = 5e-4;
  shape.a0_m_s2 = 0.3;
  shape.burst2_m_s2 = 1.7;
  shape.burst3_m_s2 = 2.9;
  return shape;
}

TEST(LcmTelemetry, LogOfASyntheticShiftGivesTheInProcessCriteria) {
  const test::SyntheticShift shape = shift_with_bursts();
  const ScratchDir scratch("synthetic");
  const fs::path log = scratch / "shift.lcmlog";
  log_synthetic_shift(shape, log);
  const calib::ShiftTrace original = shape.build();

  const bus::LogTrace from_log = bus::read_lcm_log_trace(log);
  EXPECT_EQ(from_log.plant_messages, original.size());
  EXPECT_EQ(from_log.tcu_messages, original.size());
  EXPECT_EQ(from_log.dropped_samples, 0U);
  ASSERT_EQ(from_log.trace.size(), original.size());
  EXPECT_EQ(from_log.trace.sync_request, original.sync_request);
  EXPECT_EQ(from_log.trace.gear_position_ref_mm, original.gear_position_ref_mm);

  // Through the CSV text as the tool writes it and the evaluator reads it.
  const calib::EvaluationSettings settings = test::SyntheticShift::settings();
  const calib::TraceFile csv = calib::parse_trace_csv(calib::format_trace_csv(from_log.trace, settings), "log.csv");
  const calib::ShiftCriteria expected = calib::evaluate_shift(original, settings);
  ASSERT_TRUE(expected.shift_ok) << expected.failure;
  // The builder's analytic phase instants confirm the evaluator saw the intended shift.
  EXPECT_NEAR(expected.t_begin_s, shape.t_request_s, 1e-9);
  EXPECT_NEAR(expected.t_end_s, shape.t_end(), 1e-6);
  test::expect_identical_criteria(calib::evaluate_shift(csv.trace, csv.settings), expected);
}

TEST(LcmTelemetry, Lcm2CsvToolWritesATraceTheEvaluatorReads) {
  const test::SyntheticShift shape = shift_with_bursts();
  const ScratchDir scratch("lcm2csv");
  const fs::path& dir = scratch.path();
  log_synthetic_shift(shape, dir / "shift.lcmlog");
  const std::string cmd = std::string(AMTCAL_LCM2CSV_EXE) + " " + (dir / "shift.lcmlog").string() + " --out " +
                          (dir / "shift.csv").string() + " --sync-mm 23 > " + (dir / "stdout.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const calib::TraceFile csv = calib::read_trace_csv(dir / "shift.csv");
  EXPECT_EQ(csv.settings.sync_position_mm, 23.0);
  test::expect_identical_criteria(calib::evaluate_shift(csv.trace, csv.settings),
                                  calib::evaluate_shift(shape.build(), test::SyntheticShift::settings()));

  // A file that is not an LCM log: exit code 2, no output file.
  const std::string bad = std::string(AMTCAL_LCM2CSV_EXE) + " " + (dir / "shift.csv").string() + " --out " +
                          (dir / "bad.csv").string() + " 2> " + (dir / "stderr.txt").string();
  const int status = std::system(bad.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
  EXPECT_FALSE(fs::exists(dir / "bad.csv"));
}

TEST(LcmTelemetry, PlantSamplesBeforeTheFirstTcuStateAreDroppedAndCounted) {
  const ScratchDir scratch("join");
  const fs::path log = scratch / "join.lcmlog";
  {
    bus::LcmPublisher publisher("file://" + log.string() + "?mode=w");
    for (int i = 0; i < 5; ++i) {
      const double t = 0.001 * i;
      ASSERT_TRUE(publisher.publish(bus::to_lcm(test::distinct_plant_outputs(t))));
      if (i >= 2) {  // the TCU starts publishing at t = 2 ms, without a position reference
        tcu::TcuState s{};
        ASSERT_TRUE(publisher.publish(bus::to_lcm(tcu::safe_outputs(), s, bus::TcuShiftTelemetry{i >= 3, {}}, t)));
      }
    }
  }
  const bus::LogTrace lt = bus::read_lcm_log_trace(log);
  EXPECT_EQ(lt.plant_messages, 5U);
  EXPECT_EQ(lt.tcu_messages, 3U);
  EXPECT_EQ(lt.dropped_samples, 2U);
  EXPECT_EQ(lt.trace.time_s, (std::vector<double>{0.002, 0.003, 0.004}));
  EXPECT_EQ(lt.trace.sync_request, (std::vector<double>{0.0, 1.0, 1.0}));
  EXPECT_TRUE(lt.trace.gear_position_ref_mm.empty());  // no valid reference: column absent
}

}  // namespace
}  // namespace amtcal
