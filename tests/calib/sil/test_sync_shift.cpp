// SiL run kind (a): the synchronizer shift (thesis §3.4, Fig. 6.4) with the real TCU actuator
// control against the plant.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "amtcal/calib/sync_shift.hpp"
#include "amtcal/calib/trace_csv.hpp"

using namespace amtcal::calib;

namespace {

SyncShiftBench& default_bench() {
  static SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  return bench;
}

SyncShiftRun run_with(double t1, double t2, double t3, SyncController c = SyncController::Asmc) {
  SyncShiftRun r;
  r.t1_ms = t1;
  r.t2_ms = t2;
  r.t3_ms = t3;
  r.controller = c;
  return r;
}

}  // namespace

TEST(SyncShift, DefaultShiftEngagesSecondThroughTheFiveStagesInOrder) {
  const SyncShiftResult r = default_bench().run(SyncShiftRun{});
  ASSERT_TRUE(r.completed(2)) << r.failure(2);
  EXPECT_EQ(r.final_engaged_gear, 2);
  // Stage numbers of thesis §2.1.2 (0 = free in neutral).
  const std::vector<int> expected{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(r.stage_sequence, expected);
  const ShiftCriteria& c = r.criteria;
  std::printf("tsyn %.2f t1 %.2f t2 %.2f t3 %.2f D %.4f apos %.4f jpos %.4f jneg %.4f wear %.3f enrms %.3f\n", c.tsyn_ms,
              c.t1_ms, c.t2_ms, c.t3_ms, c.D_m_s3, c.apos_m_s2, c.jpos_m_s3, c.jneg_m_s3, c.wear_J.value_or(-1),
              c.e_nrms_pct.value_or(-1));
}

TEST(SyncShiftExplore, Picks) {
  for (auto c : all_controllers()) {
    for (auto t : std::vector<std::vector<double>>{{76, 84, 82}, {92, 182, 84}, {216, 242, 227}, {200, 100, 80}, {100, 80, 100}, {100,100,100}}) {
      const SyncShiftResult r = default_bench().run(run_with(t[0], t[1], t[2], c));
      const ShiftCriteria& k = r.criteria;
      std::printf("%s %g/%g/%g ok=%d %s tsyn %.2f t1 %.2f t2 %.2f t3 %.2f D %.4f apos %.4f jpos %.4f jneg %.4f wear %.3f enrms %.3f emax %.3f\n",
                  controller_name(c), t[0], t[1], t[2], r.completed(2), r.failure(2).c_str(), k.tsyn_ms, k.t1_ms, k.t2_ms, k.t3_ms, k.D_m_s3,
                  k.apos_m_s2, k.jpos_m_s3, k.jneg_m_s3, k.wear_J.value_or(-1), k.e_nrms_pct.value_or(-1), k.e_max_mm.value_or(-1));
    }
  }
}

TEST(SyncShiftExplore, Dump) {
  TraceRecorder rec({"all"});
  SyncShiftRun run = run_with(100, 80, 100);
  run.tail_ms = 200;
  const SyncShiftResult r = default_bench().run(run, rec);
  FILE* f = std::fopen("/tmp/e_dump.csv", "w");
  std::fputs(rec.csv(default_bench().evaluation_settings()).c_str(), f);
  std::fclose(f);
  std::printf("%s final gear %d\n", r.failure(2).c_str(), r.final_engaged_gear);
}
