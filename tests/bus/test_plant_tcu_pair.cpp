// The plant node and the TCU node stepped in lock-step (not real time) over a socketpair and
// over the in-memory channel: the default 1->2 vehicle shift, compared with the in-process
// vehicle shift (calib::run_vehicle_shift, tcu_step against the plant in one loop). The only
// difference between the two is the bench-I/O quantization of sensors and actuator commands
// (amtcal_bench_io.dbc); bad frames on the bench I/O are counted and ignored.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/plant_node.hpp"
#include "amtcal/bus/seqpacket_can_channel.hpp"
#include "amtcal/bus/shift_telemetry.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/calib/sil/can_bus_synthesizer.hpp"
#include "amtcal/calib/sil/driver_pedal.hpp"
#include "amtcal/calib/sil/sil_coupling.hpp"
#include "amtcal/calib/sil/sil_trace_recorder.hpp"
#include "amtcal/calib/sil/vehicle_shift.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "amtcal/plant/sensors.hpp"

namespace amtcal::bus {
namespace {

using calib::VehicleShiftSetup;

struct PairRun {
  calib::TraceRecorder recorder{{"all"}};
  std::vector<int> shift_states;
  int steps = 0;
  int final_engaged_gear = 0;
  int final_tcu_gear = 0;
  int max_dtc_count = 0;
  double min_accumulator_pressure_bar = 1e9;
  bool plant_ok = true;
  ShiftEventDetector events;
  ShiftQualityMonitor quality;
  std::vector<calib::ShiftCriteria> shift_criteria;  ///< per completed shift, the evaluator's
  PlantNodeCounters plant_counters;
  TcuNodeCounters tcu_counters;
};

void note(PairRun& r, int k, const plant::PlantOutputs& truth, const plant::SensorReadings& readings,
          const tcu::TcuOutputs& out, const tcu::TcuState& st) {
  const int state = static_cast<int>(out.shift_state);
  if (r.shift_states.empty() || r.shift_states.back() != state) r.shift_states.push_back(state);
  r.max_dtc_count = std::max(r.max_dtc_count, static_cast<int>(out.active_dtc_count));
  r.min_accumulator_pressure_bar = std::min(r.min_accumulator_pressure_bar, truth.accumulator_pressure_bar);
  const tcu::ActuatorControlOutput a = calib::recorded_actuator(out, st);
  r.recorder.record(calib::SilSample{static_cast<double>(k) * 1e-3, &truth, &readings, &a,
                                     out.shift_state == static_cast<std::uint8_t>(tcu::ShiftState::Synchronize)});
  r.steps = k;
  r.final_engaged_gear = truth.engaged_gear;
  r.final_tcu_gear = static_cast<int>(out.current_gear);
  const double t = static_cast<double>(k) * 1e-3;
  const auto e =
      r.events.step(t, ShiftStatus{out.shift_state, static_cast<uint8_t>(out.current_gear),
                                   static_cast<uint8_t>(out.target_gear), static_cast<uint8_t>(st.shift_kind)});
  if (auto c =
          r.quality.step(t, truth, out.shift_state == static_cast<std::uint8_t>(tcu::ShiftState::Synchronize), e)) {
    r.shift_criteria.push_back(*c);
  }
}

/// The in-process vehicle shift's loop (calib/src/sil/vehicle_shift.cpp: sensors of state k, the ECU
/// frames of ms k, tcu_step, advance with its outputs), written out here so the bench-I/O
/// quantization can be switched in without a bus: sensors and actuator command go through
/// the same encode -> decode as the frames. Unquantized it must be run_vehicle_shift itself.
/// A constant sensor error of +-half the bench-I/O LSB on the signals that time a shift: gear
/// position (LSB 0.001 mm) and the three speeds (LSB 0.25 1/min).
struct SensorOffset {
  float position_mm = 0.0F;
  float speed_rpm = 0.0F;
};

PairRun run_reference(const VehicleShiftSetup& setup, int last_step, bool quantize, SensorOffset offset = {}) {
  plant::Plant plant(plant::lupo_amt_parameters(),
                     setup.launch_from_standstill
                         ? plant::OperatingPoint::neutral_idle_standstill()
                         : plant::OperatingPoint::first_gear_driving(setup.start_engine_speed_rpm));
  plant::SensorModel sensors(setup.seed,
                             setup.noise ? plant::SensorNoiseParams{} : plant::SensorNoiseParams::noiseless());
  tcu::TcuState st{};
  tcu::tcu_init(st);
  const tcu::TcuCalibration cal = tcu::default_calibration();
  calib::CanBusSynthesizer bus;
  BenchIoSender tx;
  BenchIoReceiver sensor_rx(BenchIoReceiver::Side::Tcu), actuator_rx(BenchIoReceiver::Side::Plant);
  calib::DriverPedal driver_pedal(setup.accelerator_pedal_pct, setup.pedal_after_launch_pct, cal.launch);
  PairRun r;
  for (int k = 0; k <= last_step; ++k) {
    const plant::PlantOutputs truth = plant.outputs();
    const plant::SensorReadings readings = sensors.read(truth, setup.battery_voltage_V, truth.time_s);
    tcu::TcuInputs in{};
    in.sensors = calib::to_tcu_sensors(readings);
    in.sensors.gear_position_mm += offset.position_mm;
    in.sensors.engine_speed_rpm += offset.speed_rpm;
    in.sensors.input_shaft_speed_rpm += offset.speed_rpm;
    in.sensors.output_shaft_speed_rpm += offset.speed_rpm;
    if (quantize) {
      const auto f = tx.sensor_frames(in.sensors);
      sensor_rx.step(f.data(), static_cast<uint32_t>(f.size()));
      for (uint32_t i = 0; i < kBenchIoSensorMessageCount; ++i) {
        const auto m = static_cast<BenchIoMessage>(i);
        decode_sensor_frame(m, sensor_rx.last_accepted(m), in.sensors);
      }
    }
    in.driver = tcu::DriverInputs{tcu::SelectorLever::Drive, setup.mode, false, false};
    const calib::BusSignals sig = calib::vehicle_bus_signals(truth, driver_pedal.pedal_pct(), setup.mode);
    bus.fill(static_cast<std::uint32_t>(k), sig, in);
    const tcu::TcuOutputs out = tcu::tcu_step(st, cal, in);
    note(r, k, truth, readings, out, st);
    if (k == last_step) break;
    driver_pedal.step(truth);
    const calib::DriverAndRoad scene{driver_pedal.pedal_pct(), 0.0, setup.road_grade_rad};
    tcu::TcuOutputs applied = out;
    if (quantize) {
      const auto f = tx.actuator_frames(out);
      actuator_rx.step(f.data(), static_cast<uint32_t>(f.size()));
      decode_actuator_frame(BenchIoMessage::Valves, actuator_rx.last_accepted(BenchIoMessage::Valves), applied);
      decode_actuator_frame(BenchIoMessage::Engine, actuator_rx.last_accepted(BenchIoMessage::Engine), applied);
    }
    if (!plant.advance(calib::to_plant_inputs(applied, setup.battery_voltage_V, scene), 1e-3).ok()) {
      r.plant_ok = false;
      break;
    }
  }
  return r;
}

/// Both nodes over the two ends of a channel pair, one lock-step cycle per millisecond:
/// plant sends (sensors of its state k, ECU frames of ms k), TCU steps, plant takes the
/// actuator frames and advances — the order of calib::run_vehicle_shift.
PairRun run_pair(CanChannel& plant_end, CanChannel& tcu_end, const VehicleShiftSetup& setup, int last_step) {
  PlantNode plant(plant::lupo_amt_parameters(), setup);
  TcuNodeOptions o;
  o.bench_io = true;
  o.hardwired_driver = tcu::DriverInputs{tcu::SelectorLever::Drive, setup.mode, false, false};
  TcuNode tcu_node(o);
  PairRun r;
  for (int k = 0; k <= last_step; ++k) {
    const plant::PlantOutputs truth = plant.outputs();
    plant.send_frames(plant_end);
    tcu_node.step(tcu_end);
    const tcu::TcuOutputs& out = tcu_node.outputs();
    note(r, k, truth, plant.readings(), out, tcu_node.state());
    if (k == last_step) break;
    if (!plant.receive_and_advance(plant_end)) {
      r.plant_ok = false;
      break;
    }
  }
  r.plant_counters = plant.counters();
  r.tcu_counters = tcu_node.counters();
  return r;
}

// One in-process run and its two references, shared by the tests below (each run is seconds).
struct Runs {
  // The thesis default (Fig. 2.33): launch at 30 % pedal, 20 % in 1st, Comfort, power upshift 1->2.
  VehicleShiftSetup setup = calib::default_vehicle_shift_setup();
  calib::TraceRecorder in_process{{"all"}};
  calib::VehicleShiftResult ref;
  PairRun plain;  ///< the test's loop without quantization (= the in-process run, asserted)
  PairRun pair;
  /// The loop with constant sensor offsets of -/+ half the bench-I/O LSB (SensorOffset): how far
  /// a sub-LSB perturbation alone moves each shift's phase boundaries.
  std::vector<PairRun> offset;
  Runs() {
    ref = calib::run_vehicle_shift(plant::lupo_amt_parameters(), setup, &in_process);
    plain = run_reference(setup, ref.steps, false);
    for (const float sign : {-1.0F, 1.0F}) {
      offset.push_back(run_reference(setup, ref.steps, false, SensorOffset{sign * 0.5e-3F, sign * 0.125F}));
    }
    auto bus = SeqpacketCanChannel::make_pair(false);
    if (bus.status.ok()) pair = run_pair(*bus.a, *bus.b, setup, ref.steps);
  }
};

const Runs& runs() {
  static const Runs r;
  return r;
}

std::string csv(const calib::TraceRecorder& r) { return r.csv(calib::EvaluationSettings{}); }

TEST(PlantTcuPair, TheReferenceLoopIsTheInProcessVehicleShift) {
  // Guards the exactness argument below: without quantization the test's loop gives the
  // in-process run's trace bit for bit.
  const Runs& x = runs();
  ASSERT_FALSE(x.ref.error.has_value()) << x.ref.error->describe();
  const PairRun& plain = x.plain;
  ASSERT_TRUE(plain.plant_ok);
  EXPECT_EQ(plain.shift_states, x.ref.shift_states);
  EXPECT_TRUE(csv(plain.recorder) == csv(x.in_process)) << "the test's loop no longer is calib::run_vehicle_shift";
}

TEST(PlantTcuPair, NodesOverASocketpairAddNothingButTheBenchIoQuantization) {
  // Both nodes in lock-step over socketpair(SEQPACKET) frames = the in-process loop with
  // sensors and actuator command passed through the bench-I/O codec, bit for bit: frame
  // transport, E2E, splitting of the DBC and bench-I/O traffic and the order of events add
  // nothing.
  const Runs& x = runs();
  ASSERT_TRUE(x.pair.plant_ok);
  const PairRun quantized = run_reference(x.setup, x.ref.steps, true);
  EXPECT_EQ(x.pair.steps, x.ref.steps);
  EXPECT_EQ(x.pair.shift_states, quantized.shift_states);
  EXPECT_TRUE(csv(x.pair.recorder) == csv(quantized.recorder));
  // Every frame arrived and passed E2E; nothing waited, timed out or was de-energized.
  const PlantNodeCounters& p = x.pair.plant_counters;
  const TcuNodeCounters& t = x.pair.tcu_counters;
  EXPECT_EQ(p.bench_rx.accepted, 2U * static_cast<uint64_t>(x.ref.steps));
  EXPECT_EQ(t.bench_rx.accepted, 4U * static_cast<uint64_t>(x.ref.steps + 1));
  EXPECT_EQ(p.bench_rx.crc_errors + p.bench_rx.sequence_errors + p.bench_rx.wrong_dlc + p.bench_rx.timeouts, 0U);
  EXPECT_EQ(t.bench_rx.crc_errors + t.bench_rx.sequence_errors + t.bench_rx.wrong_dlc + t.bench_rx.timeouts, 0U);
  EXPECT_EQ(p.safe_steps + p.waiting_steps + t.waiting_steps + p.unknown_frames, 0U);
  EXPECT_EQ(t.rx.overflow_frames + p.rx.overflow_frames, 0U);
  // TCU_Status every 10 ms reached the plant node (the engine ECU's view of the intervention).
  EXPECT_EQ(p.tcu_status_frames, (static_cast<uint64_t>(x.ref.steps) + 9U) / 10U);  // steps 0, 10, ..
}

TEST(PlantTcuPair, TwoNodeRunMakesTheInProcessDecisionsAndShiftsWithinTheQuantizationSensitivity) {
  // The bus adds nothing but the bench-I/O quantization (test above, bit for bit). Its steps
  // (<= half an LSB: 0.0005 mm, 0.125 1/min, 5e-5 duty, ...) reach the TCU's sliding-mode and
  // current loops, which switch on errors of that size, so the continuous signals differ. Every
  // decision must be the same; the criteria of each shift, measured from its own start, stay
  // within twice the shift's sensitivity to a sub-LSB sensor perturbation, measured here: the
  // same loop with constant offsets of +-half an LSB on the gear position and the three speeds
  // (docs/BUSES.md "Lock-step comparison"; at least 1 ms). Absolute instants are not compared: the driver's pedal
  // change at lock-up (calib::DriverPedal) moves with the launch, and the 1->2 trigger with it.
  const Runs& x = runs();
  ASSERT_FALSE(x.ref.error.has_value());
  ASSERT_TRUE(x.pair.plant_ok);
  // Launch N->1 and the 1->2 upshift, each TorqueDown .. TorqueUp, Idle, in both runs; 2nd engaged.
  const std::vector<int> one_shift{1, 2, 3, 4, 5, 6, 7, 0};
  std::vector<int> two_shifts(one_shift);
  two_shifts.insert(two_shifts.end(), one_shift.begin(), one_shift.end());
  EXPECT_TRUE(x.ref.synchronized_s.has_value()) << "in-process 1->2 completes";
  EXPECT_EQ(x.ref.final_engaged_gear, 2);
  EXPECT_EQ(x.ref.shift_states, two_shifts);
  EXPECT_EQ(x.pair.shift_states, x.ref.shift_states);
  EXPECT_EQ(x.pair.final_engaged_gear, x.ref.final_engaged_gear);
  EXPECT_EQ(x.pair.final_tcu_gear, x.ref.final_tcu_gear);
  EXPECT_EQ(x.pair.max_dtc_count, x.ref.max_dtc_count);
  // 1 bar: 20 x the pressure sensor's noise, far from the TCU's supply threshold decisions.
  EXPECT_NEAR(x.pair.min_accumulator_pressure_bar, x.ref.min_accumulator_pressure_bar, 1.0);

  // Per completed shift (the launch N->1, then the 1->2 upshift), the evaluator with the shift's
  // own positions on the trace from request to completion.
  ASSERT_EQ(x.pair.shift_criteria.size(), 2U);
  ASSERT_EQ(x.plain.shift_criteria.size(), 2U);
  for (const PairRun& o : x.offset) ASSERT_EQ(o.shift_criteria.size(), 2U);
  for (std::size_t i = 0; i < x.pair.shift_criteria.size(); ++i) {
    SCOPED_TRACE("completed shift " + std::to_string(i));
    const calib::ShiftCriteria& a = x.plain.shift_criteria[i];
    const calib::ShiftCriteria& b = x.pair.shift_criteria[i];
    std::printf(
        "shift %zu: %s / %s; t1 %.2f/%.2f t2 %.2f/%.2f t3 %.2f/%.2f tsyn %.2f/%.2f ms, D %.4f/%.4f, apos %.4f/%.4f, "
        "jpos %.3f/%.3f, jneg %.3f/%.3f, wear %.4f/%.4f\n",
        i, a.shift_ok ? "ok" : a.failure.c_str(), b.shift_ok ? "ok" : b.failure.c_str(), a.t1_ms, b.t1_ms, a.t2_ms,
        b.t2_ms, a.t3_ms, b.t3_ms, a.tsyn_ms, b.tsyn_ms, a.D_m_s3, b.D_m_s3, a.apos_m_s2, b.apos_m_s2, a.jpos_m_s3,
        b.jpos_m_s3, a.jneg_m_s3, b.jneg_m_s3, a.wear_J.value_or(0), b.wear_J.value_or(0));
    ASSERT_TRUE(a.shift_ok) << a.failure;
    ASSERT_TRUE(b.shift_ok) << b.failure;
    // Twice the single-offset sensitivity: quantization perturbs every sample by up to half an LSB.
    const auto bound_ms = [&](double calib::ShiftCriteria::*field) {
      double worst = 0.0;
      for (const PairRun& o : x.offset) worst = std::max(worst, std::abs(o.shift_criteria[i].*field - a.*field));
      return std::max(2.0 * worst, 1.0);
    };
    const double t2_t3_ms = std::max(bound_ms(&calib::ShiftCriteria::t2_ms), bound_ms(&calib::ShiftCriteria::t3_ms));
    std::printf("  bounds from the +-half-LSB runs: t1 %.2f, t2/t3 %.2f, tsyn %.2f ms\n",
                bound_ms(&calib::ShiftCriteria::t1_ms), t2_t3_ms, bound_ms(&calib::ShiftCriteria::tsyn_ms));
    EXPECT_NEAR(a.t1_ms, b.t1_ms, bound_ms(&calib::ShiftCriteria::t1_ms));
    EXPECT_NEAR(a.tsyn_ms, b.tsyn_ms, bound_ms(&calib::ShiftCriteria::tsyn_ms));
    // The t2/t3 boundary (|delta omega| below the synchronized threshold) is ill-conditioned: delta
    // omega creeps to zero at the end of locking, so half an LSB moves it by 4-9 ms (the sum t2 + t3
    // = tsyn - t1 does not move). The quantization error differs sample by sample, which two
    // constant offsets bound only sparsely: 1.5 x the doubled constant-offset spread.
    EXPECT_NEAR(a.t2_ms, b.t2_ms, 1.5 * t2_t3_ms);
    EXPECT_NEAR(a.t3_ms, b.t3_ms, 1.5 * t2_t3_ms);
    // D (eq. 4.5) and wear (eq. 4.12) integrate over the phases: a boundary moved by several ms in
    // the shortest phase (the launch's t2, ~60-110 ms) changes them by up to ~10 %.
    const auto rel = [](double ref, double got) { return std::abs(got - ref) <= 0.10 * std::abs(ref); };
    EXPECT_TRUE(rel(a.D_m_s3, b.D_m_s3)) << a.D_m_s3 << " vs " << b.D_m_s3;
    ASSERT_EQ(a.wear_J.has_value(), b.wear_J.has_value());
    if (a.wear_J) {
      EXPECT_TRUE(rel(*a.wear_J, *b.wear_J)) << *a.wear_J << " vs " << *b.wear_J;
    }
    // apos, jpos, jneg are peaks of the (differentiated) seat acceleration at the moving boundary;
    // only their direction is a decision (measured magnitudes differ by up to ~30 %).
    EXPECT_EQ(a.apos_m_s2 > 0.0, b.apos_m_s2 > 0.0);
    EXPECT_EQ(a.jpos_m_s3 > 0.0, b.jpos_m_s3 > 0.0);
    EXPECT_EQ(a.jneg_m_s3 < 0.0, b.jneg_m_s3 < 0.0);
  }
  std::printf(
      "in-process: %zu shifts completed (1->2 trigger %s, synchronized %s, final gear %d, min accumulator %.3f bar); "
      "pair: final gear %d, min accumulator %.3f bar\n",
      x.plain.shift_criteria.size(), x.ref.trigger_s ? "yes" : "no", x.ref.synchronized_s ? "yes" : "no",
      x.ref.final_engaged_gear, x.ref.min_accumulator_pressure_bar, x.pair.final_engaged_gear,
      x.pair.min_accumulator_pressure_bar);
  std::printf("shift states:");
  for (int st : x.pair.shift_states) std::printf(" %d", st);
  std::printf("\n");
}

}  // namespace
}  // namespace amtcal::bus
