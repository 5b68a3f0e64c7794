// The real SocketCAN path: a raw socket on vcan0. Creates vcan0 when it can (root and the
// vcan module); on a kernel without CAN (EAFNOSUPPORT) or without vcan it skips with the
// reason — a skip, never a pass.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "amtcal/bus/socketcan_channel.hpp"

namespace amtcal::bus {
namespace {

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

}  // namespace
}  // namespace amtcal::bus
