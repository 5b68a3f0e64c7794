// The real SocketCAN path: a raw socket on vcan0. Creates vcan0 when it can (root and the
// vcan module); on a kernel without CAN (EAFNOSUPPORT) or without vcan it skips with the
// reason — a skip, never a pass. The last test runs amtcal-tcu-node and amtcal-plant-node as
// two processes on vcan0 through the default vehicle shift, with candump watching the bus.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "amtcal/bus/socketcan_channel.hpp"
#include "amtcal/calib/sil/vehicle_shift.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "child_process.hpp"
#include "scratch_dir.hpp"
#include "text_file.hpp"

namespace amtcal::bus {
namespace {

using amtcal::test::read_text;

using std::chrono::milliseconds;

TEST(SocketCan, OpeningAMissingInterfaceSaysWhy) {
  const auto r = SocketCanChannel::open("amtcalnone0", false);
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.channel, nullptr);
  // Without kernel CAN the socket itself fails; with it, the interface is missing.
  if (r.status.code == CanErrorCode::NoCanSupport) {
    EXPECT_NE(r.status.message.find("this kernel has no CAN support"), std::string::npos) << r.status.message;
  } else {
    EXPECT_EQ(r.status.code, CanErrorCode::NoSuchInterface) << r.status.message;
  }
  EXPECT_EQ(SocketCanChannel::open("", false).status.code, CanErrorCode::NoSuchInterface);
}

/// Why vcan0 cannot be used here, or empty when it is up (created if needed).
std::string prepare_vcan0() {
  const int s = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT) return "this kernel has no CAN support (socket(PF_CAN) gives EAFNOSUPPORT)";
    return std::string("socket(PF_CAN) failed: ") + std::strerror(err);
  }
  ::close(s);
  if (std::system("ip link show vcan0 > /dev/null 2>&1") != 0) {
    std::system("modprobe vcan > /dev/null 2>&1");
    if (std::system("ip link add dev vcan0 type vcan > /dev/null 2>&1") != 0) {
      return "vcan0 does not exist and 'ip link add dev vcan0 type vcan' failed (needs root and the vcan module)";
    }
  }
  std::system("ip link set vcan0 mtu 72 > /dev/null 2>&1");  // CAN FD where allowed
  if (std::system("ip link set up vcan0 > /dev/null 2>&1") != 0) return "'ip link set up vcan0' failed (needs root)";
  return "";
}

TEST(SocketCan, FramesCrossVcan0BetweenTwoSockets) {
  const std::string why_not = prepare_vcan0();
  if (!why_not.empty()) GTEST_SKIP() << why_not;
  auto a = SocketCanChannel::open("vcan0", false);
  auto b = SocketCanChannel::open("vcan0", false);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  CanWireFrame f;
  f.can_id = 0x200U;
  f.len = 8;
  for (uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(i * 17U);
  ASSERT_TRUE(a.channel->write(f, milliseconds(100)).ok());
  CanWireFrame got;
  const CanStatus s = b.channel->read(got, milliseconds(1000));
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(got.can_id, f.can_id);
  EXPECT_EQ(got.len, f.len);
  EXPECT_EQ(got.data, f.data);
  EXPECT_EQ(b.channel->read(got, milliseconds(20)).code, CanErrorCode::Timeout);
}

TEST(SocketCan, PlantAndTcuNodesRunTheVehicleShiftOverVcan0) {
  const std::string why_not = prepare_vcan0();
  if (!why_not.empty()) GTEST_SKIP() << why_not;
  // The in-process run says what the pair must show: its outcome over the same plant time.
  const calib::VehicleShiftSetup setup;
  const calib::VehicleShiftResult ref = calib::run_vehicle_shift(plant::lupo_amt_parameters(), setup);
  ASSERT_FALSE(ref.error.has_value()) << ref.error->describe();
  const double plant_s = static_cast<double>(ref.steps) / 1000.0;

  const test::ScratchDir scratch("vcan_pair");  // outlives the child processes writing into it
  const std::filesystem::path& dir = scratch.path();
  const bool have_candump = std::system("command -v candump > /dev/null 2>&1") == 0;
  std::unique_ptr<test::ChildProcess> dump;
  if (have_candump)
    dump =
        std::make_unique<test::ChildProcess>(test::spawn({"candump", "-L", "vcan0"}, (dir / "candump.log").string()));
  test::ChildProcess tcu_node(test::spawn({AMTCAL_TCU_NODE_EXE, "--channel", "socketcan", "--interface", "vcan0",
                                           "--bench-io", "--duration-s", std::to_string(plant_s + 15.0)},
                                          (dir / "tcu.txt").string()));
  std::vector<std::string> plant_args{AMTCAL_PLANT_NODE_EXE,   "--channel", "socketcan",
                                      "--interface",           "vcan0",     "--duration-s",
                                      std::to_string(plant_s), "--wait-s",  "10"};
  if (ref.synchronized_s) plant_args.push_back("--until-shift");
  test::ChildProcess plant_node(test::spawn(plant_args, (dir / "plant.txt").string()));
  const int status = plant_node.wait_exit(std::chrono::milliseconds(static_cast<int>(plant_s * 1000.0) + 30000));
  tcu_node.stop();
  if (dump) dump->stop();
  const std::string report = read_text(dir / "plant.txt");
  ASSERT_TRUE(WIFEXITED(status)) << report;
  EXPECT_EQ(WEXITSTATUS(status), 0) << report;  // with --until-shift: 0 only if the 1->2 upshift completed
  // No frame was corrupted (sequence errors and timeouts are the scheduler's, not asserted).
  EXPECT_NE(report.find(" 0 wrong DLC, 0 CRC errors,"), std::string::npos) << report;
  // The TCU ran the in-process run's state sequence (TCU_Status samples it every 10 ms, so
  // only the launch's end, back to Idle, is certain to be seen) and ended in the same gear.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, std::regex("engaged gear (-?[0-9]+)"))) << report;
  EXPECT_EQ(std::stoi(m[1]), ref.final_engaged_gear) << report;
  EXPECT_NE(report.find(ref.synchronized_s ? "1->2 upshift completed" : "1->2 upshift not completed"),
            std::string::npos)
      << report;
  if (have_candump) {
    // candump shows the DBC's messages and the bench I/O.
    const std::string log = read_text(dir / "candump.log");
    for (const char* id : {" vcan0 100#", " vcan0 110#", " vcan0 120#", " vcan0 130#", " vcan0 200#", " vcan0 210#",
                           " vcan0 300#", " vcan0 301#", " vcan0 302#", " vcan0 303#", " vcan0 310#", " vcan0 311#"}) {
      EXPECT_NE(log.find(id), std::string::npos) << id;
    }
  }
}

}  // namespace
}  // namespace amtcal::bus
