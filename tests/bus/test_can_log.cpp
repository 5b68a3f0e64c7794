// CAN logs: the candump log line of each frame type, as can-utils' lib.c writes them, and the
// logging channel, which logs exactly what passes through it with its direction.
#include <gtest/gtest.h>

#include <linux/can.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "amtcal/bus/can_log.hpp"
#include "amtcal/bus/memory_can_channel.hpp"
#include "scratch_dir.hpp"

namespace amtcal::bus {
namespace {

CanWireFrame frame(canid_t id, std::initializer_list<uint8_t> bytes, bool fd = false, uint8_t fd_flags = 0) {
  CanWireFrame f;
  f.can_id = id;
  f.fd = fd;
  f.fd_flags = fd_flags;
  for (uint8_t b : bytes) f.data[f.len++] = b;
  return f;
}

TEST(CanLog, LinesInCandumpLogFormat) {
  const int64_t t = 1766400000123456;
  EXPECT_EQ(candump_log_line(frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF}), t, "vcan0", CanLogDirection::Sent),
            "(1766400000.123456) vcan0 123#DEADBEEF T\n");
  EXPECT_EQ(candump_log_line(frame(0x7FF, {}), 5, "can1", CanLogDirection::Received), "(0.000005) can1 7FF# R\n");
  EXPECT_EQ(candump_log_line(frame(0x12345678U | CAN_EFF_FLAG, {0x01}), t, "vcan0", CanLogDirection::Sent),
            "(1766400000.123456) vcan0 12345678#01 T\n");
  EXPECT_EQ(candump_log_line(frame(0x100U | CAN_RTR_FLAG, {}), t, "vcan0", CanLogDirection::Received),
            "(1766400000.123456) vcan0 100#R R\n");
  CanWireFrame remote = frame(0x101U | CAN_RTR_FLAG, {});
  remote.len = 4;
  EXPECT_EQ(candump_log_line(remote, t, "vcan0", CanLogDirection::Sent), "(1766400000.123456) vcan0 101#R4 T\n");
  EXPECT_EQ(candump_log_line(frame(0x200, {0x11, 0x22}, true, CANFD_BRS), t, "vcan0", CanLogDirection::Sent),
            "(1766400000.123456) vcan0 200##11122 T\n");
  EXPECT_EQ(
      candump_log_line(frame(CAN_ERR_FLAG | 0x40U, {0, 0, 0, 0, 0, 0, 0, 0}), t, "vcan0", CanLogDirection::Received),
      "(1766400000.123456) vcan0 20000040#0000000000000000 R\n");
}

TEST(CanLog, TheLoggingChannelLogsWhatPassesWithItsDirection) {
  test::ScratchDir dir("can-log");
  const std::string path = (dir.path() / "bus.log").string();
  std::string error;
  auto log = CandumpLog::open(path, "mem", error);
  ASSERT_TRUE(log) << error;
  MemoryCanChannel::Pair pair = MemoryCanChannel::make_pair(2, false);
  LoggingCanChannel logged(*pair.a, *log);
  EXPECT_TRUE(logged.write(frame(0x200, {0xAA}), std::chrono::milliseconds(0)).ok());
  EXPECT_TRUE(logged.write(frame(0x201, {0xBB}), std::chrono::milliseconds(0)).ok());
  EXPECT_FALSE(logged.write(frame(0x202, {0xCC}), std::chrono::milliseconds(0)).ok());  // queue full: not sent
  ASSERT_TRUE(pair.b->write(frame(0x100, {0x01, 0x02}), std::chrono::milliseconds(0)).ok());
  CanWireFrame in;
  EXPECT_TRUE(logged.read(in, std::chrono::milliseconds(0)).ok());
  EXPECT_FALSE(logged.read(in, std::chrono::milliseconds(0)).ok());  // nothing more: nothing logged
  EXPECT_EQ(log->frames(), 3U);
  EXPECT_EQ(log->write_failures(), 0U);
  // Line by line: the file holds every line before the log is closed.
  std::ifstream f(path);
  std::string line, ids;
  int lines = 0;
  while (std::getline(f, line)) {
    ++lines;
    const std::size_t space = line.find(' ');
    ASSERT_EQ(line.substr(space + 1, 4), "mem ") << line;
    ids += line.substr(space + 5) + ";";
  }
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(ids, "200#AA T;201#BB T;100#0102 R;");
}

TEST(CanLog, AFileThatCannotBeCreatedIsOneLineNamingIt) {
  std::string error;
  EXPECT_FALSE(CandumpLog::open("/nonexistent-dir/x.log", "can0", error));
  EXPECT_EQ(error, "/nonexistent-dir/x.log: cannot create the CAN log: No such file or directory");
}

}  // namespace
}  // namespace amtcal::bus
