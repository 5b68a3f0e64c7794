// Robustness of the plant API: impossible inputs give clear errors and leave the plant usable;
// solver failures name time, component and flag; snapshot/restore reproduces a run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plant_test_scenarios.hpp"

using namespace amtcal::plant;
using namespace amtcal::plant::testing;

TEST(PlantRobustness, NaNVoltageAndNegativeTimeStepAreClearErrors) {
  const PlantParams p = lupo_amt_parameters();
  Plant plant(p, bench_neutral_before_second(p));
  PlantInputs in = constant_pcv1_current(p, 1.2);
  ASSERT_TRUE(plant.advance(in, 1e-3).ok());
  const PlantSnapshot before = plant.snapshot();

  PlantInputs bad = in;
  bad.pcv1_voltage_V = std::numeric_limits<double>::quiet_NaN();
  const AdvanceResult nan_result = plant.advance(bad, 1e-3);
  ASSERT_FALSE(nan_result.ok());
  EXPECT_EQ(nan_result.error().component, "inputs");
  EXPECT_NE(nan_result.error().message.find("pcv1_voltage_V"), std::string::npos);
  EXPECT_DOUBLE_EQ(nan_result.error().time_s, before.time_s);

  const AdvanceResult dt_result = plant.advance(in, -1e-3);
  ASSERT_FALSE(dt_result.ok());
  EXPECT_NE(dt_result.error().message.find("dt_s"), std::string::npos);

  // The plant was not touched: restoring and advancing gives the same result as advancing.
  plant.restore(before);
  const AdvanceResult a = plant.advance(in, 1e-3);
  ASSERT_TRUE(a.ok());
  EXPECT_DOUBLE_EQ(a.outputs().time_s, before.time_s + 1e-3);
  EXPECT_TRUE(std::isfinite(a.outputs().pcv1_pressure_bar));
}

TEST(PlantRobustness, SolverFailureNamesTimeComponentAndFlagAndRestoreRecovers) {
  PlantParams p = lupo_amt_parameters();
  Plant good(p, bench_neutral_before_second(p));
  const PlantSnapshot start = good.snapshot();
  // A massless PCV2 plunger makes the right-hand side non-finite as soon as the valve is driven.
  p.pcv2.plunger_mass_kg = 0.0;
  Plant broken(p, bench_neutral_before_second(p));
  PlantInputs in;
  in.pcv2_voltage_V = 6.0;
  AdvanceResult r = broken.advance(in, 1e-3);
  for (int k = 0; k < 20 && r.ok(); ++k) r = broken.advance(in, 1e-3);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().component, "PCV2");
  EXPECT_LT(r.error().solver_flag, 0);
  EXPECT_GE(r.error().time_s, 0.0);
  EXPECT_FALSE(r.error().message.empty());
  // It stays failed until restored.
  EXPECT_FALSE(broken.advance(PlantInputs{}, 1e-3).ok());
  broken.restore(start);
  // Restored into the failed plant's parameters the state is still unusable for PCV2, but an
  // undriven valve advances again.
  EXPECT_TRUE(broken.advance(PlantInputs{}, 1e-3).ok());
}

TEST(PlantRobustness, RestoringASnapshotReproducesTheRun) {
  const PlantParams p = lupo_amt_parameters();
  Plant plant(p, bench_neutral_before_second(p));
  const PlantInputs approach = constant_pcv1_current(p, 0.0);
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(plant.advance(approach, 1e-3).ok());
  const PlantSnapshot saved = plant.snapshot();
  const PlantInputs shift = constant_pcv1_current(p, 1.3);
  auto run = [&]() {
    std::vector<PlantOutputs> trace;
    for (int k = 0; k < 120; ++k) {
      const AdvanceResult r = plant.advance(shift, 1e-3);
      EXPECT_TRUE(r.ok());
      trace.push_back(r.outputs());
    }
    return trace;
  };
  const std::vector<PlantOutputs> first = run();
  const SolverStats after_first = plant.solver_stats();
  plant.restore(saved);
  const std::vector<PlantOutputs> second = run();
  plant.restore(saved);
  const std::vector<PlantOutputs> third = run();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    // From a restore the run is bit-identical (what an optimizer relies on).
    EXPECT_EQ(second[k].gear_position_mm, third[k].gear_position_mm);
    EXPECT_EQ(second[k].input_shaft_speed_rpm, third[k].input_shaft_speed_rpm);
    EXPECT_EQ(second[k].active_sync_stage, third[k].active_sync_stage);
  }
  // The original continuation was not re-initialized at the snapshot time, the restored one
  // is: the runs differ within the integration tolerance, which near the ring impact can decide
  // whether the sleeve rebounds once. They must agree on the outcome.
  const auto engaged_at = [](const std::vector<PlantOutputs>& trace) {
    for (const PlantOutputs& o : trace) {
      if (o.engaged_gear == 2) return o.time_s;
    }
    return -1.0;
  };
  EXPECT_EQ(second.back().engaged_gear, 2);
  EXPECT_NEAR(engaged_at(first), engaged_at(second), 0.01);
  EXPECT_NEAR(first.back().input_shaft_speed_rpm, second.back().input_shaft_speed_rpm, 0.01 * 938.0);
  EXPECT_EQ(first.back().engaged_gear, 2);
  EXPECT_GT(after_first.roots_found, 5);
  EXPECT_GT(plant.solver_stats().reinits, after_first.reinits);
}
