// Map round trip (built by tests/calib/sil/map_round_trip/ against a TCU whose tables were
// generated from a campaign's maps): campaign -> map CSV -> cmake/generators -> rebuilt tcu ->
// SiL shifts that follow the map.
//  1. The rebuilt TCU's compiled tables are the campaign's maps: at every breakpoint the
//     float of the CSV value, between breakpoints the linear interpolation, beyond them clamped.
//  2. SiL synchronizer shifts with the durations the rebuilt TCU looks up (tcu::lookup_trajectory
//     on tcu::compiled_trajectory_maps(), as tcu_step does when a shift starts), at the grid
//     points and half-way between them, in every mode:
//       * the shift completes and tsyn lies between t1 + t3 of the map less kTsynShortfall and
//         t1 + t2 + t3 plus kTsynOverrun (t2 is the latest end of the synchronization, which ends
//         once the synchronizer is synchronized; the sleeve reaches the end window before the
//         reference ends);
//       * at grid points tsyn and D are the map's predicted criteria (the same deterministic run);
//       * the mode order of D is preserved: D(comfort) <= D(middle) <= D(sport).
//  3. The complete TCU (tcu_step with its default calibration, which points at the compiled
//     tables) in the vehicle shift: the 1->2 power upshift's trajectory phases last the t1, t2,
//     t3 that the CSV map gives at the latched shift speed (interpolated here independently),
//     in comfort and in sport.
// The bench is the campaign's default (SyncBenchSetup defaults, ASMC, 60 ms tail).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "amtcal/calib/formats/map_csv.hpp"
#include "amtcal/calib/sil/sil_trace_recorder.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/calib/sil/vehicle_shift.hpp"
#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/trajectory_map.hpp"

using namespace amtcal;
using namespace amtcal::calib;
namespace fs = std::filesystem;

namespace {

/// tsyn may fall short of t1 + t3 by this fraction (end window 1.5 mm before the end position,
/// measured up to 13 % on comfort picks) and exceed t1 + t2 + t3 by at most 1 %.
constexpr double kTsynShortfall = 0.20;
constexpr double kTsynOverrun = 0.01;

std::vector<TrajectoryMapFile> campaign_maps() {
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(AMTCAL_ROUND_TRIP_MAP_DIR)) {
    if (e.path().extension() == ".csv") paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<TrajectoryMapFile> maps;
  for (const fs::path& p : paths) maps.push_back(read_map_csv(p));
  return maps;
}

tcu::Gear gear(int g) { return tcu::forward_gear(static_cast<std::uint32_t>(g)); }

tcu::TrajectoryDurations compiled(const TrajectoryMapFile& m, tcu::DrivingMode mode, double speed_rpm) {
  tcu::TrajectoryDurations d{0.0F, 0.0F, 0.0F};
  const bool found = tcu::lookup_trajectory(tcu::compiled_trajectory_maps(), gear(m.gear_from), gear(m.gear_to), m.kind,
                                            mode, static_cast<float>(speed_rpm), 0.0F, d);
  EXPECT_TRUE(found) << m.name << " is not in the rebuilt TCU";
  return d;
}

const tcu::DrivingMode kModes[3] = {tcu::DrivingMode::Comfort, tcu::DrivingMode::Middle, tcu::DrivingMode::Sport};

}  // namespace

TEST(MapRoundTrip, RebuiltTcuTablesAreTheCampaignMaps) {
  const std::vector<TrajectoryMapFile> maps = campaign_maps();
  ASSERT_GE(maps.size(), 2U);
  ASSERT_EQ(tcu::compiled_trajectory_maps().count, maps.size());
  for (const TrajectoryMapFile& m : maps) {
    const std::vector<double>& x = m.x_shift_speed_rpm;
    for (tcu::DrivingMode mode : kModes) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        const TrajectoryCell& c = m.at(mode, 0, i);
        const tcu::TrajectoryDurations d = compiled(m, mode, x[i]);
        EXPECT_EQ(d.t1_ms, static_cast<float>(c.t1_ms)) << m.name;
        EXPECT_EQ(d.t2_ms, static_cast<float>(c.t2_ms)) << m.name;
        EXPECT_EQ(d.t3_ms, static_cast<float>(c.t3_ms)) << m.name;
        if (i + 1 < x.size()) {
          const TrajectoryCell& n = m.at(mode, 0, i + 1);
          const tcu::TrajectoryDurations h = compiled(m, mode, 0.5 * (x[i] + x[i + 1]));
          EXPECT_NEAR(h.t1_ms, 0.5 * (c.t1_ms + n.t1_ms), 1e-3) << m.name;
          EXPECT_NEAR(h.t2_ms, 0.5 * (c.t2_ms + n.t2_ms), 1e-3) << m.name;
          EXPECT_NEAR(h.t3_ms, 0.5 * (c.t3_ms + n.t3_ms), 1e-3) << m.name;
        }
      }
      const tcu::TrajectoryDurations below = compiled(m, mode, x.front() - 500.0);
      const tcu::TrajectoryDurations above = compiled(m, mode, x.back() + 500.0);
      EXPECT_EQ(below.t2_ms, static_cast<float>(m.at(mode, 0, 0).t2_ms)) << "clamped below";
      EXPECT_EQ(above.t2_ms, static_cast<float>(m.at(mode, 0, x.size() - 1).t2_ms)) << "clamped above";
    }
  }
}

TEST(MapRoundTrip, SilShiftsFollowTheMapAtAndBetweenBreakpoints) {
  std::size_t shifts = 0;
  for (const TrajectoryMapFile& m : campaign_maps()) {
    const std::vector<double>& x = m.x_shift_speed_rpm;
    std::vector<double> speeds;
    for (std::size_t i = 0; i < x.size(); ++i) {
      speeds.push_back(x[i]);
      if (i + 1 < x.size()) speeds.push_back(0.5 * (x[i] + x[i + 1]));
    }
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      const bool grid_point = k % 2 == 0;
      SyncBenchSetup setup;
      setup.from_gear = m.gear_from;
      setup.to_gear = m.gear_to;
      setup.input_shaft_speed_rpm = speeds[k];
      SyncShiftBench bench(plant::lupo_amt_parameters(), setup);
      double D[3] = {0.0, 0.0, 0.0};
      for (std::size_t mode = 0; mode < 3; ++mode) {
        const tcu::TrajectoryDurations d = compiled(m, kModes[mode], speeds[k]);
        SyncShiftRun run;
        run.t1_ms = static_cast<double>(d.t1_ms);
        run.t2_ms = static_cast<double>(d.t2_ms);
        run.t3_ms = static_cast<double>(d.t3_ms);
        const SyncShiftResult r = bench.run(run);
        ++shifts;
        const std::string where = m.name + " at " + std::to_string(speeds[k]) + " 1/min, mode " + std::to_string(mode);
        ASSERT_TRUE(r.completed(m.gear_to)) << where << ": " << r.failure(m.gear_to);
        const double sum_ms = run.t1_ms + run.t2_ms + run.t3_ms;
        EXPECT_LE(r.criteria.tsyn_ms, (1.0 + kTsynOverrun) * sum_ms) << where;
        EXPECT_GE(r.criteria.tsyn_ms, (1.0 - kTsynShortfall) * (run.t1_ms + run.t3_ms)) << where;
        if (grid_point) {
          const TrajectoryCell& c = m.at(kModes[mode], 0, k / 2);
          EXPECT_EQ(r.criteria.tsyn_ms, c.criteria[0]) << where << ": map's predicted tsyn";
          EXPECT_EQ(r.criteria.D_m_s3, c.criteria[1]) << where << ": map's predicted D";
        }
        D[mode] = r.criteria.D_m_s3;
      }
      EXPECT_LE(D[0], D[1]) << m.name << " at " << speeds[k] << ": comfort smoother than middle";
      EXPECT_LE(D[1], D[2]) << m.name << " at " << speeds[k] << ": middle smoother than sport";
    }
  }
  EXPECT_GE(shifts, 18U);
}

TEST(MapRoundTrip, TcuStepTakesTheShiftsDurationsFromTheRebuiltTables) {
  const std::vector<TrajectoryMapFile> maps = campaign_maps();
  const auto it = std::find_if(maps.begin(), maps.end(), [](const TrajectoryMapFile& m) {
    return m.gear_from == 1 && m.gear_to == 2 && m.kind == tcu::ShiftKind::PowerUpshift;
  });
  ASSERT_NE(it, maps.end()) << "the round trip's campaign must contain the 1->2 power upshift";
  const TrajectoryMapFile& m = *it;
  for (tcu::DrivingMode mode : {tcu::DrivingMode::Comfort, tcu::DrivingMode::Sport}) {
    TraceRecorder recorder({"trajectory_phase"});
    VehicleShiftSetup setup;
    setup.mode = mode;
    setup.launch_from_standstill = false;  // driving in 1st: the first trajectory is the 1->2 shift's
    setup.max_ms = 12000;                  // sport shifts late (about 7.8 s at 30 % pedal)
    const VehicleShiftResult r = run_vehicle_shift(plant::lupo_amt_parameters(), setup, &recorder);
    ASSERT_FALSE(r.error) << r.error->describe();
    ASSERT_TRUE(r.trigger_s.has_value()) << "no 1->2 shift";
    // The map at the shift speed, interpolated and clamped here (not by the TCU's code).
    const std::vector<double>& x = m.x_shift_speed_rpm;
    const double n1 = std::clamp(r.n1_at_trigger_rpm, x.front(), x.back());
    std::size_t i = 0;
    while (i + 2 < x.size() && n1 > x[i + 1]) ++i;
    const double w = (n1 - x[i]) / (x[i + 1] - x[i]);
    const TrajectoryCell& a = m.at(mode, 0, i);
    const TrajectoryCell& b = m.at(mode, 0, i + 1);
    const double expected[3] = {a.t1_ms + w * (b.t1_ms - a.t1_ms), a.t2_ms + w * (b.t2_ms - a.t2_ms),
                                a.t3_ms + w * (b.t3_ms - a.t3_ms)};
    // Phase lengths in 1 ms steps of the first trajectory (the 1->2 shift; the strategy may
    // go on to 3rd later) from the recorded trajectory phase (1 = t1, 2 = t2, 3 = t3, 4 done).
    ASSERT_EQ(recorder.extra_names().size(), 1U);
    double steps[3] = {0.0, 0.0, 0.0};
    bool started = false;
    const std::vector<double>& time_s = recorder.shift_trace().time_s;
    const std::vector<double>& phases = recorder.extra_column(0);
    for (std::size_t j = 0; j < phases.size(); ++j) {
      if (time_s[j] < *r.trigger_s - 1e-9) continue;
      const double phase = phases[j];
      const bool active = phase >= 1.0 && phase <= 3.0;
      if (started && !active) break;
      started = started || active;
      if (active) steps[static_cast<int>(phase) - 1] += 1.0;
    }
    ASSERT_TRUE(started) << "no trajectory after the trigger at " << *r.trigger_s << " s; steps " << r.steps
                         << ", samples " << phases.size() << ", synchronized " << r.synchronized_s.value_or(-1.0)
                         << " s, final gear " << r.final_engaged_gear;
    // t1 runs in full; t2 ends once the synchronizer is synchronized, at the latest after the
    // map's t2, and lasts at least the synchronized hold time; t3 ends early when the state
    // machine sees the sleeve engaged (Synchronize -> ClutchClose switches the sleeve off), so it
    // can only be shorter.
    EXPECT_NEAR(steps[0], expected[0], 2.0)
        << "t1 in mode " << static_cast<int>(mode) << " at n1 " << r.n1_at_trigger_rpm;
    EXPECT_LE(steps[1], expected[1] + 2.0) << "t2 in mode " << static_cast<int>(mode);
    EXPECT_GE(steps[1], static_cast<double>(tcu::default_actuator_calibration().trajectory.synchronized_hold_ms));
    EXPECT_GT(steps[2], 0.0);
    EXPECT_LE(steps[2], expected[2] + 2.0);
  }
}
