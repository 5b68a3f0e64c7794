// amtcal-plant-node: the vehicle-shift plant as a CAN node in real time (1 ms, CLOCK_MONOTONIC,
// absolute deadlines). It sends the TCU's sensors as bench-I/O frames (bus/amtcal_bench_io.dbc)
// and the engine/brake/selector ECUs' frames of the TCU's DBC, and applies the TCU's actuator
// frames (docs/BUSES.md). Replaces the TCU node's simulated ECUs.
//   --channel socketcan --interface vcan0   a raw CAN socket; run amtcal-tcu-node --bench-io beside it
//   --channel socketpair | memory           in-process bus; a TCU node thread is the peer
// Exit codes as every amtcal executable (calib/cli/command_line.hpp): 0 = ran (and, with
// --until-shift, the 1->2 shift completed), 1 = the run failed (--until-shift and no 1->2 shift
// completed, no TCU answered within --wait-s, or the plant failed; the reason on stderr),
// 2 = bad input (a bad option, or the channel could not be opened).
#include <fmt/core.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "amtcal/bus/node_bus.hpp"
#include "amtcal/bus/node_telemetry.hpp"
#include "amtcal/bus/periodic_timer.hpp"
#include "amtcal/bus/plant_node.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/plant/plant_params.hpp"

namespace {

using namespace amtcal;
using namespace amtcal::bus;

constexpr int64_t kStepNs = 1000000;

struct Options {
  std::string channel = "socketpair";
  std::string interface_name = "vcan0";
  double duration_s = 10.0;
  double wait_s = 10.0;
  bool until_shift = false;
  double pedal_pct = 30.0;
  int rt_priority = 0;
  std::string lcm_url;
  int lcm_every_ms = 10;
  std::string can_log;
};

int run(const Options& o) {
  NodeBus bus = open_node_bus(o.channel, o.interface_name, false, false);
  if (!bus.status.ok()) {
    fmt::print(stderr, "amtcal-plant-node: {} ({})\n", bus.status.message, to_string(bus.status.code));
    return calib::cli::kExitBadInput;
  }
  if (std::string error;
      !log_node_bus(bus, o.can_log, o.channel == "socketcan" ? o.interface_name : o.channel, error)) {
    fmt::print(stderr, "amtcal-plant-node: --can-log {}\n", error);
    return 2;
  }
  CanChannel& channel = bus.node_channel();
  std::unique_ptr<LcmPublisher> lcm;
  std::unique_ptr<PlantNodeTelemetry> telemetry;
  if (!o.lcm_url.empty()) {
    lcm = std::make_unique<LcmPublisher>(o.lcm_url);
    telemetry = std::make_unique<PlantNodeTelemetry>(*lcm, static_cast<uint32_t>(o.lcm_every_ms));
  }
  // The thesis default (Fig. 2.33): launch, drive in 1st at 20 % pedal, power upshift 1->2.
  calib::VehicleShiftSetup setup = calib::default_vehicle_shift_setup();
  setup.accelerator_pedal_pct = o.pedal_pct;

  // In-process bus: the TCU node runs in its own thread at 1 ms.
  std::atomic<bool> stop{false};
  std::thread tcu_thread;
  if (bus.peer) {
    tcu_thread = std::thread([&] {
      TcuNodeOptions to;
      to.bench_io = true;
      to.hardwired_driver = tcu::DriverInputs{tcu::SelectorLever::Drive, setup.mode, false, false};
      TcuNode tcu_node(to);
      PeriodicTimer t(kStepNs);
      t.start();
      bool on_time = true;
      while (!stop.load()) {
        tcu_node.step(*bus.peer, !on_time);
        on_time = t.wait_next();
      }
    });
  }

  const std::string scheduling = set_realtime(o.rt_priority);
  PlantNode node(plant::lupo_amt_parameters(), setup);
  const auto max_cycles = static_cast<uint64_t>((o.duration_s + o.wait_s) * 1000.0 + 0.5);
  const auto run_ms = static_cast<uint32_t>(o.duration_s * 1000.0 + 0.5);
  PeriodicTimer timer(kStepNs);
  timer.reserve(static_cast<std::size_t>(max_cycles));
  SampleStats advance_us;
  advance_us.reserve(static_cast<std::size_t>(max_cycles));
  std::vector<int> states_seen;
  bool upshift_done = false;
  int exit_code = 0;
  uint64_t shifts_evaluated = 0;
  std::optional<uint32_t> stop_at_ms;
  TcuDiagSignals diag_reported;
  timer.start();
  for (uint64_t k = 0; k < max_cycles; ++k) {
    timer.wait_next();
    const int64_t t0 = monotonic_now_ns();
    if (!node.receive_and_advance(channel)) {
      fmt::print(stderr, "amtcal-plant-node: plant failed: {}\n", node.error()->describe());
      exit_code = calib::cli::kExitRunFailed;
      break;
    }
    if (node.running()) advance_us.add(double(monotonic_now_ns() - t0) / 1000.0);
    node.send_frames(channel);
    if (!node.running() && k >= static_cast<uint64_t>(o.wait_s * 1000.0)) {
      fmt::print(stderr, "amtcal-plant-node: no actuator frames from a TCU within {:g} s\n", o.wait_s);
      exit_code = calib::cli::kExitRunFailed;
      break;
    }
    if (const TcuDiagSignals* diag = node.tcu_diag(); diag && *diag != diag_reported) {
      fmt::print("TCU_Diag at plant {} ms: {}\n", node.advanced_ms(), describe(*diag));
      diag_reported = *diag;
    }
    const TcuStatusSignals& ts = node.tcu_status();
    if (ts.seen && (states_seen.empty() || states_seen.back() != ts.shift_state)) states_seen.push_back(ts.shift_state);
    const ShiftStatus status{ts.shift_state, ts.current_gear, ts.target_gear, 0};
    if (telemetry && node.running()) {
      if (telemetry->step(node.advanced_ms(), node.outputs(), status)) ++shifts_evaluated;
    }
    // The 1->2 upshift has completed: TCU_Status reports 2nd, Idle, and the plant has it engaged.
    if (!upshift_done && ts.seen && ts.current_gear == 2U && ts.shift_state == 0U && node.outputs().engaged_gear == 2) {
      upshift_done = true;
      if (o.until_shift) stop_at_ms = node.advanced_ms() + static_cast<uint32_t>(setup.after_shift_ms);
    }
    if (stop_at_ms && node.advanced_ms() >= *stop_at_ms) break;
    if (node.advanced_ms() >= run_ms) break;
  }
  stop.store(true);
  if (tcu_thread.joinable()) tcu_thread.join();

  const PlantNodeCounters c = node.counters();
  const plant::PlantOutputs& p = node.outputs();
  fmt::print(
      "amtcal-plant-node: channel {}{}, {}, {} cycles of 1 ms, plant advanced {} ms (waited {} cycles for the TCU)\n",
      o.channel, o.channel == "socketcan" ? " " + o.interface_name : "", scheduling, timer.cycles(), node.advanced_ms(),
      c.waiting_steps);
  fmt::print("deadline misses: {}; period error |dt - 1 ms| [us]: max {:.1f}, p99.9 {:.1f}, mean {:.2f}\n",
             timer.deadline_misses(), timer.period_error_us().max(), timer.period_error_us().percentile(99.9),
             timer.period_error_us().mean());
  fmt::print("plant cycle (rx + advance) [us]: max {:.1f}, p99.9 {:.1f}, mean {:.2f}\n", advance_us.max(),
             advance_us.percentile(99.9), advance_us.mean());
  fmt::print(
      "CAN: {} frames out ({} failed); in: {} actuator frames accepted, {} wrong DLC, {} CRC errors, "
      "{} sequence errors, {} timeouts, {} unknown ids, {} TCU_Status ({} rejected), {} TCU_Diag ({} rejected), "
      "{} bad datagrams, {} not classic; {} cycles de-energized\n",
      c.tx.frames_out, c.tx.tx_failures, c.bench_rx.accepted, c.bench_rx.wrong_dlc, c.bench_rx.crc_errors,
      c.bench_rx.sequence_errors, c.bench_rx.timeouts, c.unknown_frames, c.tcu_status_frames, c.tcu_status_rejected,
      c.tcu_diag_frames, c.tcu_diag_rejected, c.rx.bad_datagrams, c.rx.not_for_tcu, c.safe_steps);
  std::string states;
  for (int s : states_seen) states += " " + std::to_string(s);
  fmt::print("TCU_Status shift states:{}\n", states.empty() ? " none" : states);
  fmt::print(
      "plant: engaged gear {}, clutch {:.3f} mm, n_e {:.1f} 1/min, n1 {:.1f} 1/min, accumulator {:.2f} bar, "
      "v {:.2f} m/s; 1->2 upshift {}\n",
      p.engaged_gear, p.clutch_position_mm, p.engine_speed_rpm, p.input_shaft_speed_rpm, p.accumulator_pressure_bar,
      p.vehicle_speed_m_s, upshift_done ? "completed" : "not completed");
  if (bus.log)
    fmt::print("CAN log {}: {} frames ({} write failures)\n", bus.log->path(), bus.log->frames(),
               bus.log->write_failures());
  if (lcm)
    fmt::print("LCM {}: {} shift_quality published, {} failures\n", lcm->url(), shifts_evaluated, lcm->failures());
  if (exit_code == 0 && o.until_shift && !upshift_done) {
    fmt::print(stderr, "amtcal-plant-node: --until-shift: the 1->2 upshift did not complete\n");
    exit_code = calib::cli::kExitRunFailed;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"amtcal-plant-node: the plant in real time as a CAN node against amtcal-tcu-node (docs/BUSES.md)"};
  Options o;
  app.add_option("--channel", o.channel, "socketcan, socketpair or memory (the latter two with a TCU thread)")
      ->check(CLI::IsMember({"socketcan", "socketpair", "memory"}));
  app.add_option("--interface", o.interface_name, "SocketCAN interface (with --channel socketcan)");
  app.add_option("--duration-s", o.duration_s, "plant time to run once the TCU answers")
      ->check(calib::cli::finite_range(0.0, kMaxNodeRunTime_s));
  app.add_option("--wait-s", o.wait_s, "give up when no TCU answers within this")
      ->check(calib::cli::finite_range(0.0, 3600.0));
  app.add_flag("--until-shift", o.until_shift,
               "stop 300 ms after the 1->2 upshift has completed (exit 1 if it does not)");
  app.add_option("--pedal-pct", o.pedal_pct, "accelerator pedal")->check(calib::cli::finite_range(0.0, 100.0));
  app.add_option("--rt-priority", o.rt_priority, "SCHED_FIFO priority (0: default scheduling)")
      ->check(CLI::Range(0, 99));
  app.add_option("--lcm-url", o.lcm_url,
                 "publish plant_state and shift_quality on this LCM URL (memq://, file://, tcpq://)");
  app.add_option("--can-log", o.can_log, "write every frame sent and received to this file (candump log format)");
  app.add_option("--lcm-every-ms", o.lcm_every_ms, "plant_state period")->check(CLI::Range(1, 1000));
  return calib::cli::run_main(app, argc, argv, [&o] { return run(o); });
}
