// LCM between two processes without multicast: tcpq://127.0.0.1:PORT through LCM's Java
// TCP hub. Skips (with the reason) where no Java runtime or no lcm.jar is installed.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal/bus/lcm_publisher.hpp"
#include "amtcal/bus/telemetry_messages.hpp"
#include "child_process.hpp"
#include "lcm_test_messages.hpp"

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
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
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

TEST(LcmTcpq, PlantStateCrossesProcessesThroughTheTcpHub) {
  if (!java_available()) GTEST_SKIP() << "no Java runtime ('java -version' fails): the LCM TCP hub cannot run";
  if (!std::filesystem::exists(kLcmJar)) GTEST_SKIP() << kLcmJar << " not found (Debian package liblcm-java)";
  const int port = free_loopback_port();
  ASSERT_GT(port, 0);
  const std::string url = "tcpq://127.0.0.1:" + std::to_string(port);

  const pid_t hub_pid = ::fork();
  ASSERT_GE(hub_pid, 0);
  if (hub_pid == 0) {
    const std::string port_arg = std::to_string(port);
    ::execlp("java", "java", "-cp", kLcmJar, "lcm.lcm.TCPService", port_arg.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  test::ChildProcess hub(hub_pid);
  bool hub_up = false;
  for (int i = 0; i < 300 && !hub_up; ++i) {  // up to 15 s for the JVM
    hub_up = accepts_connections(port);
    if (!hub_up) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(hub_up) << "LCM TCP hub did not listen on port " << port;

  // The publisher is another process: it sends one message every 20 ms until stopped,
  // so the subscriber need not be connected before the first one.
  const pid_t publisher_pid = ::fork();
  ASSERT_GE(publisher_pid, 0);
  if (publisher_pid == 0) {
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

}  // namespace
}  // namespace amtcal
