// amtcal-tcu-node: the TCU as a CAN node, tcu_step every 1 ms on CLOCK_MONOTONIC (absolute
// deadlines), with a deadline-miss counter and a jitter report (docs/BUSES.md).
//   --channel socketcan --interface vcan0   a raw CAN socket (needs kernel CAN support)
//   --channel socketpair | memory           in-process bus; a simulated engine/brake/selector
//                                           ECU thread is the peer
//   --bench-io                              sensors and actuators over the bench-I/O frames, against
//                                           amtcal-plant-node (lever hard-wired to Drive)
// Exit code 0 = ran for --duration-s, 2 = bad input: a bad option, or the channel could not be
// opened (reason on stderr); calib/cli/command_line.hpp.
#include <fmt/core.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "amtcal/bus/lcm_publisher.hpp"
#include "amtcal/bus/node_bus.hpp"
#include "amtcal/bus/node_telemetry.hpp"
#include "amtcal/bus/periodic_timer.hpp"
#include "amtcal/bus/remote_ecu_simulator.hpp"
#include "amtcal/bus/tcu_diag_text.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/bus/telemetry_messages.hpp"
#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace {

using namespace amtcal::bus;

constexpr int64_t kStepNs = static_cast<int64_t>(amtcal::tcu::kStepTime_us) * 1000;

struct Options {
  std::string channel = "socketpair";
  std::string interface_name = "vcan0";
  bool fd = false;
  bool simulate_ecus = false;
  bool bench_io = false;
  double duration_s = 10.0;
  int rt_priority = 0;
  std::string lcm_url;
  int lcm_every_ms = 10;
  std::string can_log;
};

int run(const Options& o) {
  NodeBus bus = open_node_bus(o.channel, o.interface_name, o.fd, o.simulate_ecus);
  if (!bus.status.ok()) {
    fmt::print(stderr, "amtcal-tcu-node: {} ({})\n", bus.status.message, to_string(bus.status.code));
    return amtcal::calib::cli::kExitBadInput;
  }
  if (std::string error;
      !log_node_bus(bus, o.can_log, o.channel == "socketcan" ? o.interface_name : o.channel, error)) {
    fmt::print(stderr, "amtcal-tcu-node: --can-log {}\n", error);
    return 2;
  }
  CanChannel& channel = bus.node_channel();
  std::unique_ptr<LcmPublisher> lcm;
  std::unique_ptr<TcuNodeTelemetry> telemetry;
  if (!o.lcm_url.empty()) {
    lcm = std::make_unique<LcmPublisher>(o.lcm_url);
    telemetry = std::make_unique<TcuNodeTelemetry>(*lcm, static_cast<uint32_t>(o.lcm_every_ms));
  }

  // The peer ECUs run in their own thread at 1 ms (not real-time: they only feed the bus).
  std::atomic<bool> stop{false};
  RemoteEcuSimulator ecus;
  std::thread peer_thread;
  if (bus.peer) {
    peer_thread = std::thread([&] {
      PeriodicTimer t(kStepNs);
      t.start();
      while (!stop.load()) {
        ecus.step_1ms(*bus.peer);
        t.wait_next();
      }
    });
  }

  const std::string scheduling = set_realtime(o.rt_priority);
  const auto steps = static_cast<uint64_t>(o.duration_s * 1000.0 + 0.5);
  TcuNodeOptions node_options;
  if (o.bench_io) {
    node_options.bench_io = true;
    node_options.hardwired_driver.lever = amtcal::tcu::SelectorLever::Drive;
  }
  TcuNode node(node_options);
  PeriodicTimer timer(kStepNs);
  timer.reserve(static_cast<std::size_t>(steps));
  SampleStats step_time_us;
  step_time_us.reserve(static_cast<std::size_t>(steps));
  TcuDiagSignals diag_reported;
  timer.start();
  for (uint64_t k = 0; k < steps; ++k) {
    const bool on_time = timer.wait_next();
    const int64_t t0 = monotonic_now_ns();
    node.step(channel, !on_time);
    step_time_us.add(double(monotonic_now_ns() - t0) / 1000.0);
    // What TCU_Diag carries, printed when it changes (after the step, outside the timed part).
    const amtcal::tcu::TcuOutputs& out = node.outputs();
    const TcuDiagSignals diag{out.active_dtc_count, out.fault_reaction_level, out.warning_lamp,
                              out.latest_confirmed_dtc, out.latest_confirmed_dtc_status};
    if (node.running() && diag != diag_reported) {
      fmt::print("TCU_Diag at {} ms: {}\n", node.state().step_count, describe(diag));
      diag_reported = diag;
    }
    // After TCU step n (step_count n): tcu_state after steps 1, 1 + N, ..; time = n ms.
    if (telemetry && node.running()) {
      const uint64_t n = node.state().step_count;
      telemetry->step(n - 1U, double(n) * 1e-3, node.outputs(), node.state());
    }
  }
  stop.store(true);
  if (peer_thread.joinable()) peer_thread.join();

  const TcuNodeCounters& c = node.counters();
  const auto& ems = node.can_rx().message[0];
  fmt::print("amtcal-tcu-node: channel {}{}, {}, {} steps of 1 ms ({:.1f} s)\n", o.channel,
             o.channel == "socketcan" ? " " + o.interface_name : "", scheduling, timer.cycles(), o.duration_s);
  fmt::print("deadline misses: {} (releases skipped: {})\n", timer.deadline_misses(), timer.skipped_releases());
  fmt::print("period error |dt - 1 ms| [us]: max {:.1f}, p99.9 {:.1f}, p99 {:.1f}, mean {:.2f} (n = {})\n",
             timer.period_error_us().max(), timer.period_error_us().percentile(99.9),
             timer.period_error_us().percentile(99.0), timer.period_error_us().mean(), timer.period_error_us().count());
  fmt::print("wake-up latency [us]: max {:.1f}, p99.9 {:.1f}, mean {:.2f}\n", timer.latency_us().max(),
             timer.latency_us().percentile(99.9), timer.latency_us().mean());
  fmt::print("step time (rx + tcu_step + tx) [us]: max {:.1f}, p99.9 {:.1f}, mean {:.2f}\n", step_time_us.max(),
             step_time_us.percentile(99.9), step_time_us.mean());
  fmt::print(
      "CAN: {} frames in, {} out, {} tx failures, {} bad datagrams, {} not for the TCU, {} error frames, "
      "{} bus-off, {} overflow; can_rx: {} unknown ids, EMS_Engine {} CRC errors, {} timeouts\n",
      c.rx.frames_in, c.tx.frames_out, c.tx.tx_failures, c.rx.bad_datagrams, c.rx.not_for_tcu, c.rx.error_frames,
      c.rx.bus_off_events, c.rx.overflow_frames, node.can_rx().unknown_frames, ems.crc_errors, ems.timeouts);
  if (o.bench_io) {
    fmt::print(
        "bench I/O: waited {} steps for the plant; sensor frames {} accepted, {} wrong DLC, {} CRC errors, "
        "{} sequence errors, {} timeouts; TCU: gear {}, shift state {}\n",
        c.waiting_steps, c.bench_rx.accepted, c.bench_rx.wrong_dlc, c.bench_rx.crc_errors, c.bench_rx.sequence_errors,
        c.bench_rx.timeouts, static_cast<int>(node.outputs().current_gear),
        static_cast<int>(node.outputs().shift_state));
  }
  if (bus.log)
    fmt::print("CAN log {}: {} frames ({} write failures)\n", bus.log->path(), bus.log->frames(),
               bus.log->write_failures());
  if (telemetry)
    fmt::print("LCM {}: {} shift events published, {} failures\n", lcm->url(), telemetry->events(), lcm->failures());
  if (bus.peer) {
    fmt::print("simulated ECUs: {} frames sent ({} failed), {} TCU_Status and {} TCU_Diag received\n",
               ecus.frames_sent(), ecus.send_failures(), ecus.tcu_status_frames(), ecus.tcu_diag_frames());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"amtcal-tcu-node: the TCU at 1 ms as a CAN node (docs/BUSES.md)"};
  Options o;
  app.add_option("--channel", o.channel, "socketcan, socketpair or memory")
      ->check(CLI::IsMember({"socketcan", "socketpair", "memory"}));
  app.add_option("--interface", o.interface_name, "SocketCAN interface (with --channel socketcan)");
  app.add_flag("--fd", o.fd, "enable CAN FD frames");
  app.add_flag("--simulate-ecus", o.simulate_ecus, "with socketcan: also run the simulated ECUs on the interface");
  app.add_flag("--bench-io", o.bench_io, "sensors/actuators over the bench-I/O frames (against amtcal-plant-node)");
  app.add_option("--duration-s", o.duration_s, "run time")
      ->check(amtcal::calib::cli::finite_range(0.0, kMaxNodeRunTime_s));
  app.add_option("--rt-priority", o.rt_priority, "SCHED_FIFO priority (0: default scheduling)")
      ->check(CLI::Range(0, 99));
  app.add_option("--lcm-url", o.lcm_url,
                 "publish tcu_state and shift_event on this LCM URL (memq://, file://, tcpq://)");
  app.add_option("--can-log", o.can_log, "write every frame sent and received to this file (candump log format)");
  app.add_option("--lcm-every-ms", o.lcm_every_ms, "tcu_state period")->check(CLI::Range(1, 1000));
  return amtcal::calib::cli::run_main(app, argc, argv, [&o] { return run(o); });
}
