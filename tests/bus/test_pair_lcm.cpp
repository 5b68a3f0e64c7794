// LCM telemetry of the two nodes and of amtcal-sil, never multicast: the lock-step node pair
// publishes on memq:// (subscribed in process) and on file:// (read back from the log); amtcal-sil
// writes a file:// log. Checked: a shift_event for every state-machine transition the TCU made,
// and the published shift_quality equals the evaluator (calib::evaluate_shift) on the same trace.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal/bus/lcm_log_trace.hpp"
#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/node_telemetry.hpp"
#include "amtcal/bus/plant_node.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/bus/telemetry_messages.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "scratch_dir.hpp"

namespace amtcal::bus {
namespace {

struct Sink {
  std::vector<amtcal_lcm::shift_event> events;
  std::vector<amtcal_lcm::shift_quality> qualities;
  std::vector<amtcal_lcm::plant_state> plant;
  std::vector<amtcal_lcm::tcu_state> tcu;
  void on_event(const lcm::ReceiveBuffer*, const std::string&, const amtcal_lcm::shift_event* m) {
    events.push_back(*m);
  }
  void on_quality(const lcm::ReceiveBuffer*, const std::string&, const amtcal_lcm::shift_quality* m) {
    qualities.push_back(*m);
  }
  void on_plant(const lcm::ReceiveBuffer*, const std::string&, const amtcal_lcm::plant_state* m) {
    plant.push_back(*m);
  }
  void on_tcu(const lcm::ReceiveBuffer*, const std::string&, const amtcal_lcm::tcu_state* m) { tcu.push_back(*m); }
  void subscribe(lcm::LCM& l) {
    l.subscribe(kShiftEventChannel, &Sink::on_event, this);
    l.subscribe(kShiftQualityChannel, &Sink::on_quality, this);
    l.subscribe(kPlantStateChannel, &Sink::on_plant, this);
    l.subscribe(kTcuStateChannel, &Sink::on_tcu, this);
  }
};

/// LCM encoding with utime cleared: equal bytes = every field equal.
template <typename M>
std::vector<uint8_t> bytes(M m) {
  m.utime = 0;
  std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

struct PairOutcome {
  std::vector<int> tcu_states;                 ///< the TCU's shift_state, repeats merged
  std::vector<calib::ShiftCriteria> expected;  ///< the evaluator on the test's own shift traces
  calib::ShiftTrace last_trace;
};

/// The launch from standstill (N -> 1, a complete shift through every state) in lock-step,
/// both nodes publishing on `url`; `sink` (memq) is drained every cycle. The test keeps its own
/// trace of each shift as the plant side sees it (plant truth, shift state from TCU_Status)
/// and evaluates it.
PairOutcome run_pair_with_telemetry(const std::string& url, Sink* sink, int cycles) {
  LcmPublisher lcm(url);
  if (sink) sink->subscribe(lcm.lcm());
  auto bus = MemoryCanChannel::make_pair(256, false);
  const calib::VehicleShiftSetup setup;
  PlantNode plant(plant::lupo_amt_parameters(), setup);
  TcuNodeOptions o;
  o.bench_io = true;
  o.hardwired_driver.lever = tcu::SelectorLever::Drive;
  TcuNode tcu_node(o);
  TcuNodeTelemetry tcu_tm(lcm, 10U);
  PlantNodeTelemetry plant_tm(lcm, 1U);
  PairOutcome r;
  calib::ShiftTrace trace;
  calib::EvaluationSettings settings;
  uint8_t last_plant_side_state = 0;
  for (int k = 0; k < cycles; ++k) {
    plant.send_frames(*bus.a);
    tcu_node.step(*bus.b);
    tcu_tm.step(tcu_node.state().step_count, static_cast<double>(k) * 1e-3, tcu_node.outputs(), tcu_node.state());
    const int st = tcu_node.outputs().shift_state;
    if (r.tcu_states.empty() || r.tcu_states.back() != st) r.tcu_states.push_back(st);
    EXPECT_TRUE(plant.receive_and_advance(*bus.a));
    const TcuStatusSignals& ts = plant.tcu_status();
    const plant::PlantOutputs& p = plant.outputs();
    plant_tm.step(plant.advanced_ms(), p, ShiftStatus{ts.shift_state, ts.current_gear, ts.target_gear, 0});
    // Independent bookkeeping: from leaving Idle to returning to it.
    const bool starts = last_plant_side_state == 0 && ts.shift_state != 0;
    if (starts) {
      trace = calib::ShiftTrace{};
      // The shift's own positions: the launch N -> 1 moves the sleeve to 10 mm (PCV2 side).
      settings = calib::shift_evaluation_settings(ts.current_gear, ts.target_gear);
    }
    if (starts || (last_plant_side_state != 0)) {
      trace.time_s.push_back(p.time_s);
      trace.gear_position_mm.push_back(p.gear_position_mm);
      trace.sync_speed_difference_rad_s.push_back(p.sync_speed_difference_rad_s);
      trace.seat_accel_m_s2.push_back(p.seat_accel_m_s2);
      trace.sync_friction_torque_Nm.push_back(p.sync_friction_torque_Nm);
      trace.engine_speed_rpm.push_back(p.engine_speed_rpm);
      trace.input_shaft_speed_rpm.push_back(p.input_shaft_speed_rpm);
      trace.sync_request.push_back(ts.shift_state == static_cast<uint8_t>(tcu::ShiftState::Synchronize) ? 1.0 : 0.0);
      if (ts.shift_state == 0) {
        r.expected.push_back(calib::evaluate_shift(trace, settings));
        r.last_trace = trace;
      }
    }
    last_plant_side_state = ts.shift_state;
    if (sink) {
      while (lcm.lcm().handleTimeout(0) > 0) {
      }
    }
  }
  EXPECT_EQ(lcm.failures(), 0U);
  return r;
}

constexpr int kCycles = 1500;  // the launch completes within about 1 s of plant time

void expect_events_follow_the_tcu(const std::vector<amtcal_lcm::shift_event>& events, const std::vector<int>& states) {
  // One event per transition; the first leaves the initial Idle.
  ASSERT_EQ(events.size(), states.front() == 0 ? states.size() - 1 : states.size());
  const std::size_t first = states.front() == 0 ? 1 : 0;
  using E = amtcal_lcm::shift_event;
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].shift_state, states[first + i]);
    const int to = states[first + i];
    const int from = first + i == 0 ? 0 : states[first + i - 1];
    int8_t expected = E::STATE_CHANGED;
    if (to == 8)
      expected = E::ABORTED;
    else if (from == 0)
      expected = E::REQUESTED;
    else if (to == 0)
      expected = E::COMPLETED;
    else if (to == 5)
      expected = E::SYNC_STARTED;
    else if (from == 5)
      expected = E::SYNCHRONIZED;
    EXPECT_EQ(events[i].event, expected) << "transition " << from << " -> " << to;
  }
}

TEST(PairLcm, MemqCarriesAShiftEventPerTransitionAndTheEvaluatorsShiftQuality) {
  Sink sink;
  const PairOutcome r = run_pair_with_telemetry("memq://", &sink, kCycles);
  ASSERT_GE(r.tcu_states.size(), 3U);
  ASSERT_EQ(r.tcu_states.back(), 0) << "the launch did not complete within the run";
  expect_events_follow_the_tcu(sink.events, r.tcu_states);
  EXPECT_EQ(sink.events.front().to_gear, 1);  // the launch: N -> 1
  // shift_quality once per completed shift, equal to the evaluator on that shift's trace.
  ASSERT_EQ(r.expected.size(), 1U);
  ASSERT_EQ(sink.qualities.size(), 1U);
  EXPECT_EQ(bytes(sink.qualities[0]), bytes(to_lcm(r.expected[0])));
  EXPECT_FALSE(r.last_trace.time_s.empty());
  std::printf("launch N->1 criteria: %s\n", r.expected[0].shift_ok ? "shift ok" : r.expected[0].failure.c_str());
  EXPECT_EQ(sink.plant.size(), static_cast<std::size_t>(kCycles));      // plant_state every 1 ms
  EXPECT_EQ(sink.tcu.size(), static_cast<std::size_t>(kCycles) / 10U);  // tcu_state every 10 ms
}

TEST(PairLcm, FileLogHoldsTheSameMessages) {
  const test::ScratchDir dir("pair_lcm");
  const std::string log = (dir / "pair.lcmlog").string();
  const PairOutcome r = run_pair_with_telemetry("file://" + log + "?mode=w", nullptr, kCycles);
  ASSERT_EQ(r.expected.size(), 1U);
  Sink sink;
  {
    LcmPublisher reader("file://" + log + "?mode=r&speed=0");
    sink.subscribe(reader.lcm());
    while (reader.lcm().handleTimeout(100) > 0) {
    }
  }
  expect_events_follow_the_tcu(sink.events, r.tcu_states);
  ASSERT_EQ(sink.qualities.size(), 1U);
  EXPECT_EQ(bytes(sink.qualities[0]), bytes(to_lcm(r.expected[0])));
  // The log's plant_state, joined with its tcu_state, is a valid trace for the evaluator.
  const LogTrace t = read_lcm_log_trace(log);
  EXPECT_EQ(t.plant_messages, static_cast<std::size_t>(kCycles));
  EXPECT_EQ(t.tcu_messages, static_cast<std::size_t>(kCycles) / 10U);
}

TEST(SilLcm, AmtcalSilLogGivesTheEvaluatorsCriteria) {
  // amtcal-sil --lcm-url file://: the log's plant_state/tcu_state make the same trace as the
  // CSV, and the logged shift_quality equals the evaluator on it with the bench's settings.
  const test::ScratchDir dir("sil_lcm");
  const std::string log = (dir / "sil.lcmlog").string(), csv = (dir / "sil.csv").string();
  const std::string cmd =
      std::string(AMTCAL_SIL_EXE) + " --out " + csv + " --lcm-url 'file://" + log + "?mode=w' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const calib::TraceFile file = calib::read_trace_csv(csv);
  const LogTrace t = read_lcm_log_trace(log);
  ASSERT_EQ(t.trace.size(), file.trace.size());
  EXPECT_EQ(t.dropped_samples, 0U);
  EXPECT_EQ(t.trace.time_s, file.trace.time_s);
  EXPECT_EQ(t.trace.gear_position_mm, file.trace.gear_position_mm);
  EXPECT_EQ(t.trace.sync_request, file.trace.sync_request);
  Sink sink;
  {
    LcmPublisher reader("file://" + log + "?mode=r&speed=0");
    sink.subscribe(reader.lcm());
    while (reader.lcm().handleTimeout(100) > 0) {
    }
  }
  ASSERT_EQ(sink.qualities.size(), 1U);
  const calib::ShiftCriteria c = calib::evaluate_shift(t.trace, file.settings);
  EXPECT_TRUE(c.shift_ok) << c.failure;
  EXPECT_EQ(bytes(sink.qualities[0]), bytes(to_lcm(c)));
  ASSERT_EQ(sink.events.size(), 3U);  // SYNC_STARTED, SYNCHRONIZED, COMPLETED at the evaluator's instants
  EXPECT_EQ(sink.events[0].time_s, c.t_begin_s);
  EXPECT_EQ(sink.events[2].event, int8_t{amtcal_lcm::shift_event::COMPLETED});
  EXPECT_EQ(sink.events[2].time_s, c.t_end_s);
}

}  // namespace
}  // namespace amtcal::bus
