// amtcal-tcu-node publishes tcu_state on the LCM URL it is given: a file:// log read back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal_lcm/tcu_state.hpp"
#include "scratch_dir.hpp"

namespace amtcal {
namespace {

namespace fs = std::filesystem;

TEST(TcuNodeLcm, PublishesTcuStateEveryTenStepsToTheGivenUrl) {
  const test::ScratchDir dir("test_bus_node_lcm");
  const fs::path log = dir / "node.lcmlog";
  const std::string cmd = std::string(AMTCAL_TCU_NODE_EXE) + " --channel memory --duration-s 0.1 --lcm-url 'file://" +
                          log.string() + "?mode=w' --lcm-every-ms 10 > " + (dir / "report.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  lcm::LogFile in(log.string(), "r");
  ASSERT_TRUE(in.good());
  std::vector<amtcal_lcm::tcu_state> got;
  for (const lcm::LogEvent* e = in.readNextEvent(); e != nullptr; e = in.readNextEvent()) {
    if (e->channel == bus::kShiftEventChannel) continue;  // state-machine transitions (test_pair_lcm)
    ASSERT_EQ(e->channel, bus::kTcuStateChannel);
    amtcal_lcm::tcu_state m;
    ASSERT_GT(m.decode(e->data, 0, e->datalen), 0);
    got.push_back(m);
  }
  // 100 steps, published after steps 1, 11, .., 91: step_count and time follow the 1 ms step.
  ASSERT_EQ(got.size(), 10U);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].step_count, static_cast<int64_t>(10 * i + 1));
    EXPECT_DOUBLE_EQ(got[i].time_s, 0.001 * static_cast<double>(10 * i + 1));
    EXPECT_GT(got[i].utime, 0);
  }
}

}  // namespace
}  // namespace amtcal
