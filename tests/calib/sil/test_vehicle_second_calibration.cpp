// Lock once for a second GA-tuned calibration: tests/calib/data/actuator_retune_seed1.csv is a
// re-run of configs/tune_thesis.toml (with its engagement checks) that is not shipped
// (docs/TUNING.md). The lock-once property must not be an accident of the shipped calibration:
// with this one too, every neighbouring bench shift, the five Table 6.3 trajectories and the
// vehicle's power upshifts complete, lock on the ring once and meet the dogs under the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/sil/scenario.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/calib/sil/vehicle_shift.hpp"
#include "amtcal/tcu/actuator_calibration_ranges.hpp"
#include "amtcal/tcu/tcu.hpp"
#include "sync_run.hpp"
#include "vehicle_test_support.hpp"

using namespace amtcal::calib;

namespace {

amtcal::tcu::ActuatorCalibration second_calibration() {
  return read_actuator_calibration_csv(std::filesystem::path(AMTCAL_TEST_DATA_DIR) / "actuator_retune_seed1.csv")
      .calibration;
}

void expect_clean_engagement(const SyncShiftResult& r, int to_gear, const std::string& what) {
  ASSERT_TRUE(r.completed(to_gear)) << what << ": " << r.failure(to_gear);
  EXPECT_EQ(r.ring_locks(), 1) << what;
  ASSERT_TRUE(r.criteria.dw_at_engagement_rad_s.has_value()) << what;
  EXPECT_LT(std::abs(*r.criteria.dw_at_engagement_rad_s), kMaxDwAtEngagementDefault_rad_s) << what;
}

}  // namespace

TEST(SecondCalibration, EveryNeighbouringBenchShiftAndTable63TrajectoryLocksOnce) {
  const amtcal::tcu::ActuatorCalibration cal = second_calibration();
  ASSERT_TRUE(amtcal::tcu::actuator_calibration_valid(cal));
  int shifts = 0;
  for (const auto& entry : std::filesystem::directory_iterator(AMTCAL_SCENARIO_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("sync_", 0) != 0) continue;
    const Scenario s = load_scenario(entry.path());
    SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), s.bench);
    SyncShiftRun run = s.run;
    run.calibration = cal;
    expect_clean_engagement(bench.run(run), s.bench.to_gear, name);
    ++shifts;
  }
  EXPECT_EQ(shifts, 8);
  SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  for (const auto& t : amtcal::calib::testing::table_6_3_trajectories()) {
    SyncShiftRun run = amtcal::calib::testing::run_with(t[0], t[1], t[2]);
    run.calibration = cal;
    expect_clean_engagement(bench.run(run), 2, std::to_string(t[0]) + "/" + std::to_string(t[1]));
  }
}

TEST(SecondCalibration, VehiclePowerUpshiftsLockOnce) {
  // The shifts on which the earlier re-tune without engagement checks locked twice.
  amtcal::tcu::TcuCalibration tcu_cal = amtcal::tcu::default_calibration();
  tcu_cal.actuator = second_calibration();
  const Scenario s = load_scenario(std::filesystem::path(AMTCAL_SCENARIO_DIR) / "vehicle_upshifts_power_flat.toml");
  ASSERT_TRUE(s.vehicle.has_value());
  for (std::size_t i = 0; i < s.vehicle->runs.size(); ++i) {
    const VehicleShiftResult r =
        run_vehicle_shift(amtcal::plant::lupo_amt_parameters(), s.vehicle->runs[i], tcu_cal, nullptr);
    const std::string& shift = s.vehicle->shift_names[i];
    EXPECT_TRUE(check_vehicle_run(s.vehicle->expect, r).empty()) << shift;
    EXPECT_TRUE(r.synchronized_s.has_value()) << shift;
    EXPECT_EQ(ring_locks_in_engagement(r.sync_stages), 1) << shift;
  }
}
