// Integrated plant: shift from neutral into 2nd with constant PCV currents (Fig. 6.4, §6.2.1),
// through PCV -> shift cylinder -> sleeve/synchronizer -> driveline, all in CVODE.
#include <gtest/gtest.h>

#include <vector>

#include "plant_test_scenarios.hpp"

using namespace amtcal::plant;
using namespace amtcal::plant::testing;

namespace {
struct ShiftResult {
  double locking_start_s = -1.0, unlocking_start_s = -1.0, engaged_s = -1.0;
  std::vector<int> stage_sequence;
  double input_rpm_after = 0.0;
  int engaged_gear = 0;
  bool ok = true;
};

ShiftResult shift_into_second(double current_A) {
  const PlantParams p = lupo_amt_parameters();
  Plant plant(p, bench_neutral_before_second(p));
  const PlantInputs in = constant_pcv1_current(p, current_A);
  ShiftResult r;
  r.stage_sequence.push_back(0);
  // Constant inputs: a finer output grid costs little (no re-initialization) and resolves the
  // stage times of the fast, high-current shifts.
  constexpr double kDt_s = 0.2e-3;
  for (int k = 0; k < 1100; ++k) {
    const AdvanceResult step = plant.advance(in, kDt_s);
    if (!step.ok()) {
      ADD_FAILURE() << current_A << " A: " << step.error().component << ": " << step.error().message;
      r.ok = false;
      return r;
    }
    const PlantOutputs& o = step.outputs();
    const int stage = static_cast<int>(o.active_sync_stage);
    if (stage != r.stage_sequence.back()) r.stage_sequence.push_back(stage);
    if (o.active_sync_stage == SyncStage::Locking && r.locking_start_s < 0.0) r.locking_start_s = o.time_s;
    if (o.active_sync_stage == SyncStage::Unlocking && r.unlocking_start_s < 0.0) r.unlocking_start_s = o.time_s;
    if (o.active_sync_stage == SyncStage::Engaged && r.engaged_s < 0.0) r.engaged_s = o.time_s;
    r.input_rpm_after = o.input_shaft_speed_rpm;
    r.engaged_gear = o.engaged_gear;
  }
  return r;
}
}  // namespace

TEST(PlantShift, SynchronizationTakesLongerAsTheCurrentFalls) {
  std::vector<double> durations;
  for (int ma = 900; ma <= 2000; ma += 100) {
    const ShiftResult r = shift_into_second(ma * 1e-3);
    ASSERT_TRUE(r.ok);
    ASSERT_GT(r.locking_start_s, 0.0) << ma << " mA";
    ASSERT_GT(r.unlocking_start_s, r.locking_start_s) << ma << " mA";
    ASSERT_GT(r.engaged_s, r.unlocking_start_s) << ma << " mA";
    EXPECT_EQ(r.engaged_gear, 2) << ma << " mA";
    // In 2nd the input shaft turns with the held output: 144 1/min × 60/18 × 43/22.
    EXPECT_NEAR(r.input_rpm_after, 144.0 * 60.0 / 18.0 * 43.0 / 22.0, 0.01 * 938.0) << ma << " mA";
    durations.push_back(r.unlocking_start_s - r.locking_start_s);
  }
  // Fig. 6.4: strictly monotonic in the current.
  for (std::size_t k = 1; k < durations.size(); ++k) {
    EXPECT_LT(durations[k], durations[k - 1]) << "between " << 900 + 100 * (k - 1) << " and " << 900 + 100 * k << " mA";
  }
  // And the spread is substantial (low currents synchronize much more slowly).
  EXPECT_GT(durations.front(), 2.5 * durations.back());
}

TEST(PlantShift, StagesRunInTheThesisOrderInTheIntegratedPlant) {
  const ShiftResult r = shift_into_second(1.4);
  ASSERT_TRUE(r.ok);
  const std::vector<int> expected{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(r.stage_sequence, expected);
}
