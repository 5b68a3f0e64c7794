// LCM between two processes without multicast: tcpq://127.0.0.1:PORT through LCM's Java
// TCP hub. Skips (with the reason) where no Java runtime or no lcm.jar is installed.
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <csignal>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal/bus/lcm_log_trace.hpp"
#include "amtcal/bus/lcm_publisher.hpp"
#include "amtcal/bus/telemetry_messages.hpp"
#include "child_process.hpp"
#include "lcm_test_messages.hpp"
#include "scratch_dir.hpp"

namespace amtcal {
namespace {

constexpr const char* kLcmJar = "/usr/share/java/lcm.jar";

bool java_available() { return std::system("java -version > /dev/null 2>&1") == 0; }

/// A loopback TCP port nobody listens on right now (the kernel picks it).
int free_loopback_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  int port = -1;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(s);
  return port;
}

bool accepts_connections(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

class Receiver {
 public:
  void on_message(const lcm::ReceiveBuffer*, const std::string&, const amtcal_lcm::plant_state* m) {
    last = *m;
    ++count;
  }
  amtcal_lcm::plant_state last{};
  int count = 0;
};

/// Why the hub cannot run here, or empty.
std::string why_no_hub() {
  if (!java_available()) return "no Java runtime ('java -version' fails): the LCM TCP hub cannot run";
  if (!std::filesystem::exists(kLcmJar)) return std::string(kLcmJar) + " not found (Debian package liblcm-java)";
  return "";
}

/// LCM's TCP hub on a free loopback port, listening when this returns (port 0: failed).
struct Hub {
  int port = 0;
  std::unique_ptr<test::ChildProcess> process;
  std::string url() const { return "tcpq://127.0.0.1:" + std::to_string(port); }
};

Hub start_hub() {
  Hub h;
  const int port = free_loopback_port();
  if (port <= 0) return h;
  const pid_t pid = ::fork();
  if (pid < 0) return h;
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the hub dies with the test, even if the test aborts
    const std::string port_arg = std::to_string(port);
    ::execlp("java", "java", "-cp", kLcmJar, "lcm.lcm.TCPService", port_arg.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  h.process = std::make_unique<test::ChildProcess>(pid);
  for (int i = 0; i < 300; ++i) {  // up to 15 s for the JVM
    if (accepts_connections(port)) {
      h.port = port;
      return h;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return h;
}

using test::spawn;

TEST(LcmTcpq, PlantStateCrossesProcessesThroughTheTcpHub) {
  const std::string why = why_no_hub();
  if (!why.empty()) GTEST_SKIP() << why;
  const Hub hub = start_hub();
  ASSERT_GT(hub.port, 0) << "LCM TCP hub did not start";
  const std::string url = hub.url();

  // The publisher is another process: it sends one message every 20 ms until stopped,
  // so the subscriber need not be connected before the first one.
  const pid_t publisher_pid = ::fork();
  ASSERT_GE(publisher_pid, 0);
  if (publisher_pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    try {
      bus::LcmPublisher publisher(url);
      for (int k = 0; k < 1000; ++k) {
        publisher.publish(bus::to_lcm(test::distinct_plant_outputs(0.5 + k)));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  test::ChildProcess publisher(publisher_pid);

  lcm::LCM subscriber(url);
  ASSERT_TRUE(subscriber.good()) << url;
  Receiver rx;
  subscriber.subscribe(bus::kPlantStateChannel, &Receiver::on_message, &rx);
  for (int i = 0; i < 100 && rx.count < 3; ++i) subscriber.handleTimeout(100);
  ASSERT_GE(rx.count, 3) << "no plant_state arrived through " << url;
  EXPECT_NE(rx.last.utime, 0);
  const double t = rx.last.time_s;
  EXPECT_EQ(t, std::floor(t) + 0.5);  // one of the publisher's times
  plant::PlantOutputs expected = test::distinct_plant_outputs(t);
  const plant::PlantOutputs got = bus::from_lcm(rx.last);
  EXPECT_EQ(got.gear_position_mm, expected.gear_position_mm);
  EXPECT_EQ(got.seat_accel_m_s2, expected.seat_accel_m_s2);
  EXPECT_EQ(got.engaged_gear, expected.engaged_gear);
  EXPECT_EQ(got.active_sync_stage, expected.active_sync_stage);
}

TEST(LcmTcpq, LcmLoggerRecordsAndLcmLogplayerReplaysThroughTheHub) {
  const std::string why = why_no_hub();
  if (!why.empty()) GTEST_SKIP() << why;
  if (std::system("command -v lcm-logger > /dev/null && command -v lcm-logplayer > /dev/null") != 0) {
    GTEST_SKIP() << "lcm-logger / lcm-logplayer not installed (Debian package liblcm-bin)";
  }
  const Hub hub = start_hub();
  ASSERT_GT(hub.port, 0) << "LCM TCP hub did not start";
  const test::ScratchDir dir("test_bus_logger");
  const std::filesystem::path log = dir / "rec.lcmlog";

  // Record: lcm-logger (1.3.1 needs --lcm-url=) while this process publishes.
  {
    test::ChildProcess logger(spawn({"lcm-logger", "--lcm-url=" + hub.url(), "-f", log.string()}));
    bus::LcmPublisher publisher(hub.url());
    // Publish until the logger is seen to record (its file grows), then 20 more; bounded.
    int k = 0;
    int after_first = -1;
    for (; k < 500 && (after_first < 0 || k < after_first + 20); ++k) {
      ASSERT_TRUE(publisher.publish(bus::to_lcm(test::distinct_plant_outputs(0.001 * k))));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (after_first < 0 && std::filesystem::exists(log) && std::filesystem::file_size(log) > 0) after_first = k;
    }
    ASSERT_GE(after_first, 0) << "lcm-logger never wrote " << log;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // > its 100 ms flush interval
    logger.stop();
  }
  const bus::LogTrace recorded = bus::read_lcm_log_trace(log);
  ASSERT_GE(recorded.plant_messages, 20U);
  // A contiguous run of what was published: times 1 ms apart, every field as sent.
  for (std::size_t i = 1; i < recorded.trace.size(); ++i) {
    EXPECT_NEAR(recorded.trace.time_s[i] - recorded.trace.time_s[i - 1], 0.001, 1e-12) << i;
  }
  EXPECT_EQ(recorded.trace.seat_accel_m_s2.front(), test::distinct_plant_outputs(0.0).seat_accel_m_s2);

  // Replay: lcm-logplayer publishes the log on the hub; a subscriber here gets every message.
  lcm::LCM subscriber(hub.url());
  ASSERT_TRUE(subscriber.good());
  Receiver rx;
  subscriber.subscribe(bus::kPlantStateChannel, &Receiver::on_message, &rx);
  for (int i = 0; i < 10; ++i) subscriber.handleTimeout(20);  // subscribed at the hub before the player starts
  test::ChildProcess player(spawn({"lcm-logplayer", "--lcm-url=" + hub.url(), "--speed=4", log.string()}));
  for (int i = 0; i < 300 && rx.count < static_cast<int>(recorded.plant_messages); ++i) subscriber.handleTimeout(50);
  EXPECT_EQ(rx.count, static_cast<int>(recorded.plant_messages));
  EXPECT_EQ(rx.last.time_s, recorded.trace.time_s.back());
}

}  // namespace
}  // namespace amtcal
