// The shipped vehicle scenarios (scenarios/vehicle_*.toml, scenarios/fault_*.toml) run through
// the complete TCU against the plant and end as their [expect] table says: every up- and
// downshift completes (power and overrun, flat and 6 % uphill), and every fault ends in its
// documented safe reaction (docs/DIAGNOSTICS.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "amtcal/calib/sil/scenario.hpp"
#include "vehicle_test_support.hpp"

using namespace amtcal::calib;
using amtcal::calib::ring_locks_in_engagement;
using amtcal::calib::testing::engagement_stages_in_order;

namespace {

std::filesystem::path scenario_path(const std::string& file) {
  return std::filesystem::path(AMTCAL_SCENARIO_DIR) / file;
}

void run_file(const std::string& file) {
  const Scenario s = load_scenario(scenario_path(file));
  ASSERT_TRUE(s.vehicle.has_value()) << file;
  const amtcal::plant::PlantParams params = amtcal::plant::lupo_amt_parameters();
  for (std::size_t i = 0; i < s.vehicle->runs.size(); ++i) {
    const std::string& shift = s.vehicle->shift_names[i];
    const VehicleShiftResult r = run_vehicle_shift(params, s.vehicle->runs[i]);
    const std::vector<std::string> why = check_vehicle_run(s.vehicle->expect, r);
    std::string reasons;
    for (const std::string& w : why) reasons += "\n  " + w;
    EXPECT_TRUE(why.empty()) << file << " " << shift << ":" << reasons;
    if (s.vehicle->expect.completes) {
      EXPECT_TRUE(engagement_stages_in_order(r.sync_stages)) << file << " " << shift;
      // The one-sided SMSC that stops at synchronization (docs/TCU_CONTROL.md) keeps the sleeve
      // on the ring: one lock per attempt, no lift-off and re-impact (all 32 shifts; the file's
      // ring_locks, 1 unless a retry engages, is also checked by check_vehicle_run).
      EXPECT_EQ(ring_locks_in_engagement(r.sync_stages), s.vehicle->expect.ring_locks) << file << " " << shift;
      // Power or overrun as the file says: the engine torque's sign at the trigger.
      if (s.vehicle->runs[i].accelerator_pedal_pct > 10.0) {
        EXPECT_GT(r.engine_torque_at_trigger_Nm, 0.0) << file << " " << shift;
      } else {
        EXPECT_LT(r.engine_torque_at_trigger_Nm, 0.0) << file << " " << shift;
      }
    }
    std::printf("%s %s: %s, gear %d, level %d, lamp %d, DTCs", file.c_str(), shift.c_str(),
                r.synchronized_s ? "completes" : "does not complete", r.final_engaged_gear, r.max_fault_reaction_level,
                r.warning_lamp ? 1 : 0);
    for (std::uint8_t e : r.dtc_events) std::printf(" %s", dem_event_name(e));
    std::printf("\n");
  }
}

}  // namespace

class VehicleShiftScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(VehicleShiftScenario, EveryShiftCompletesAsExpected) { run_file(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Files, VehicleShiftScenario,
                         ::testing::Values("vehicle_upshifts_power_flat.toml", "vehicle_upshifts_power_slope.toml",
                                           "vehicle_upshifts_overrun_flat.toml", "vehicle_upshifts_overrun_slope.toml",
                                           "vehicle_downshifts_power_flat.toml", "vehicle_downshifts_power_slope.toml",
                                           "vehicle_downshifts_overrun_flat.toml",
                                           "vehicle_downshifts_overrun_slope.toml"));

class FaultScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(FaultScenario, EndsInTheDocumentedSafeReaction) { run_file(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Files, FaultScenario,
                         ::testing::Values("fault_sensor_stuck_input_shaft_speed.toml",
                                           "fault_sensor_dropout_gear_position.toml",
                                           "fault_valve_open_circuit_pcv1.toml", "fault_valve_open_circuit_clutch.toml",
                                           "fault_pressure_loss.toml", "fault_blocked_synchronizer.toml",
                                           "fault_can_engine_message_lost.toml", "fault_can_wheel_message_lost.toml"));

TEST(VehicleScenarioFiles, EveryShippedVehicleAndFaultFileLoads) {
  // The parameter lists above and the default file cover what is shipped; every file loads.
  for (const auto& e : std::filesystem::directory_iterator(AMTCAL_SCENARIO_DIR)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("vehicle_", 0) == 0 || f.rfind("fault_", 0) == 0) {
      EXPECT_NO_THROW(load_scenario(e.path())) << f;
    }
  }
}

TEST(VehicleScenarioFiles, DefaultFileIsTheThesisDefaultSetup) {
  const Scenario s = load_scenario(scenario_path("vehicle_default_1_2_fig2_33.toml"));
  ASSERT_TRUE(s.vehicle.has_value());
  ASSERT_EQ(s.vehicle->runs.size(), 1U);
  const VehicleShiftSetup& a = s.vehicle->runs[0];
  const VehicleShiftSetup b = default_vehicle_shift_setup();
  EXPECT_EQ(a.launch_from_standstill, b.launch_from_standstill);
  EXPECT_EQ(a.accelerator_pedal_pct, b.accelerator_pedal_pct);
  EXPECT_EQ(a.pedal_after_launch_pct, b.pedal_after_launch_pct);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.lever, b.lever);
  EXPECT_EQ(a.road_grade_rad, b.road_grade_rad);
  EXPECT_EQ(a.target_gear, 2);
}

TEST(VehicleScenarioFiles, BadVehicleFieldsNameFileLineAndField) {
  const auto error_of = [](const std::string& text) {
    try {
      parse_scenario(text, "bad.toml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string head = "[scenario]\nname = \"x\"\nkind = \"vehicle-shift\"\n";
  EXPECT_NE(error_of(head + "[vehicle]\nshifts = [\"1-3\"]\n").find("bad.toml:5"), std::string::npos);
  EXPECT_NE(error_of(head + "[vehicle]\nshifts = [\"1-2\"]\nroad_grade_pct = 90\n").find("road_grade_pct"),
            std::string::npos);
  EXPECT_NE(error_of(head + "[vehicle]\nshifts = [\"1-2\"]\n[fault]\nkind = \"gremlin\"\n").find("kind"),
            std::string::npos);
  EXPECT_NE(error_of(head + "[vehicle]\nshifts = [\"1-2\"]\n[expect]\ndtcs = [\"NoSuchDtc\"]\n").find("dtcs"),
            std::string::npos);
  EXPECT_NE(error_of(head + "[vehicle]\nshifts = [\"1-2\"]\nbogus = 1\n").find("bogus"), std::string::npos);
}

// [expect] completes is checked both ways: a run that completes where the file expects it not to
// is as much a deviation as one that does not complete where it should.
TEST(VehicleExpectationCheck, CompletionIsCheckedInBothDirections) {
  VehicleShiftResult completed;
  completed.trigger_s = 0.1;
  completed.synchronized_s = 0.5;
  completed.sync_stages = {0, 1, 2, 3, 4, 5};
  VehicleShiftResult not_completed;
  not_completed.trigger_s = 0.1;
  VehicleExpectation expect_completion;
  expect_completion.ring_locks = ring_locks_in_engagement(completed.sync_stages);
  VehicleExpectation expect_no_completion = expect_completion;
  expect_no_completion.completes = false;

  EXPECT_TRUE(check_vehicle_run(expect_completion, completed).empty());
  EXPECT_TRUE(check_vehicle_run(expect_no_completion, not_completed).empty());
  const std::vector<std::string> unexpected_completion = check_vehicle_run(expect_no_completion, completed);
  ASSERT_EQ(unexpected_completion.size(), 1U);
  EXPECT_NE(unexpected_completion.front().find("expected it not to"), std::string::npos);
  const std::vector<std::string> missing_completion = check_vehicle_run(expect_completion, not_completed);
  ASSERT_EQ(missing_completion.size(), 1U);
  EXPECT_NE(missing_completion.front().find("did not complete"), std::string::npos);
}
