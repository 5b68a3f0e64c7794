// SiL run kind (a): the synchronizer shift (thesis §3.4, Fig. 6.4) with the real TCU actuator
// control against the plant. Every assertion is against physics, the commanded trajectory or
// the thesis; where the controller on this plant does not reach a thesis figure the test asserts
// what it reaches and says so (docs/SCENARIOS.md, "Measured").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/map_csv.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/calib/sil/tracking_comparison.hpp"
#include "sync_run.hpp"
#include "vehicle_test_support.hpp"

using namespace amtcal::calib;

namespace {

// One pre-shift state for the whole binary: the snapshot is what every run restores.
SyncShiftBench& default_bench() {
  static SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  return bench;
}

using amtcal::calib::testing::run_with;
using amtcal::calib::testing::table_6_3_trajectories;

// Stages in the order of their first appearance.
std::vector<int> first_appearances(const std::vector<int>& seq) {
  std::vector<int> out;
  for (int s : seq) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

}  // namespace

TEST(SyncShift, DefaultShiftEngagesSecondThroughTheFiveStagesInOrder) {
  TraceRecorder rec({"output_shaft_speed_rpm"});  // an evaluator column now: accepted, always recorded
  EXPECT_TRUE(rec.extra_names().empty());
  const SyncShiftResult r = default_bench().run(SyncShiftRun{}, rec);
  ASSERT_TRUE(r.completed(2)) << r.failure(2);
  EXPECT_EQ(r.final_engaged_gear, 2);
  // Stage numbers of thesis §2.1.2 (0 = free in neutral): each stage first appears in the
  // thesis's order and the shift ends engaged. (The sleeve may lift off the ring and lock again
  // inside stages 1-2 when the controller eases the force; going back from stage 3 on is not
  // allowed.)
  const std::vector<int> expected{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(first_appearances(r.stage_sequence), expected);
  EXPECT_EQ(r.stage_sequence.back(), 5);
  const auto first3 = std::find(r.stage_sequence.begin(), r.stage_sequence.end(), 3);
  EXPECT_TRUE(std::is_sorted(first3, r.stage_sequence.end())) << "stages after unlocking must not go back";
  // In 2nd the input shaft turns with the output shaft through i2 = 43/22 (Table A.1).
  const double n1 = rec.shift_trace().input_shaft_speed_rpm.back();
  const double n2 = rec.shift_trace().output_shaft_speed_rpm.back();
  EXPECT_NEAR(n1, n2 * 43.0 / 22.0, 0.01 * n1);
  // Before the shift n1 was at the 1st-gear speed: n1 = n2 * 38/11 (the setup), so the
  // synchronizer pulled it down by the ratio step.
  EXPECT_NEAR(rec.shift_trace().input_shaft_speed_rpm.front(),
              rec.shift_trace().output_shaft_speed_rpm.front() * 38.0 / 11.0, 0.02 * 1660.0);
}

TEST(SyncShift, TsynFollowsTheCommandedTrajectory) {
  // tsyn = trigger -> sleeve inside the TCU's engaged window (1.5 mm before the end position).
  // The post-synchronization starts once the TCU has seen the synchronizer synchronized for
  // synchronized_hold_ms, at the latest after t2: so phase 3 begins within a few ms of the
  // evaluator's end of t2 (|delta omega| <= 1 rad/s in the plant) and never after t1 + t2. With a
  // short post-synchronization (t3 <= 100 ms) the sleeve follows the reference into the gear: tsyn
  // within 10 % of t1 + t2 + t3 of the moment the REFERENCE enters that window.
  const float hold_ms = amtcal::tcu::default_actuator_calibration().trajectory.synchronized_hold_ms;
  for (const auto& t :
       std::vector<std::vector<double>>{{92, 182, 84}, {76, 84, 82}, {100, 195, 100}, {100, 300, 100}}) {
    TraceRecorder rec({"trajectory_phase"});
    const SyncShiftResult r = default_bench().run(run_with(t[0], t[1], t[2]), rec);
    ASSERT_TRUE(r.completed(2)) << t[0] << "/" << t[1] << "/" << t[2] << ": " << r.failure(2);
    const double sum = t[0] + t[1] + t[2];
    const ShiftTrace& tr = rec.shift_trace();
    const EvaluationSettings es = default_bench().evaluation_settings();
    std::size_t begin = 0, ref_in = 0, post_sync = 0;
    while (begin < tr.size() && tr.sync_request[begin] < 0.5) ++begin;
    ref_in = begin;
    while (ref_in < tr.size() && std::abs(tr.gear_position_ref_mm[ref_in] - es.end_position_mm) > es.end_tolerance_mm) {
      ++ref_in;
    }
    const std::vector<double>& phase = rec.extra_column(0);
    while (post_sync < phase.size() &&
           phase[post_sync] != static_cast<double>(amtcal::tcu::TrajectoryPhase::PostSync)) {
      ++post_sync;
    }
    ASSERT_LT(ref_in, tr.size());
    ASSERT_LT(post_sync, tr.size());
    const double ref_ms = 1000.0 * (tr.time_s[ref_in] - tr.time_s[begin]);
    const double post_sync_ms = 1000.0 * (tr.time_s[post_sync] - tr.time_s[begin]);
    const double synchronized_ms = 1000.0 * (r.criteria.t3_begin_s - r.criteria.t_begin_s);
    EXPECT_LE(post_sync_ms, t[0] + t[1] + 1.0) << t[0] << "/" << t[1] << "/" << t[2];
    EXPECT_GE(post_sync_ms, synchronized_ms) << t[0] << "/" << t[1] << "/" << t[2];
    EXPECT_LE(post_sync_ms, synchronized_ms + static_cast<double>(hold_ms) + 3.0) << t[0] << "/" << t[1] << "/" << t[2];
    EXPECT_LE(ref_ms, sum);
    EXPECT_NEAR(r.criteria.tsyn_ms, ref_ms, 0.10 * sum) << t[0] << "/" << t[1] << "/" << t[2];
    EXPECT_NEAR(r.criteria.t1_ms + r.criteria.t2_ms + r.criteria.t3_ms, r.criteria.tsyn_ms, 1e-9);
  }
  // With a long t3 the released sleeve runs ahead of the reference into the gear (the ring lets
  // go with the cylinder pressurized): it arrives before t1 + t2 + t3 and after the synchronization
  // plus half of t3.
  for (const auto& t : std::vector<std::vector<double>>{{216, 242, 227}, {200, 100, 157}, {260, 100, 260}}) {
    const SyncShiftResult r = default_bench().run(run_with(t[0], t[1], t[2]));
    ASSERT_TRUE(r.completed(2)) << t[0] << "/" << t[1] << "/" << t[2] << ": " << r.failure(2);
    EXPECT_GT(r.criteria.tsyn_ms, r.criteria.t1_ms + r.criteria.t2_ms + 0.5 * t[2]);
    EXPECT_LT(r.criteria.tsyn_ms, t[0] + t[1] + t[2]);
  }
}

TEST(SyncShift, ShortPreSynchronizationWithEngineAndDiscSpeedsRunningSideBySideCompletes) {
  // With t1 = 80 ms the idling engine and the open clutch's disc pass 1500 1/min together at
  // nearly the same deceleration: the former slip-direction tracking of the open clutch
  // chattered there ("more than 200 mode changes", 48 grid points of the Table 5.1 run failed).
  for (const auto& t : std::vector<std::vector<double>>{{80, 106, 110}, {80, 110, 75}, {80, 127, 75}}) {
    const SyncShiftResult r = default_bench().run(run_with(t[0], t[1], t[2]));
    ASSERT_TRUE(r.completed(2)) << t[0] << "/" << t[1] << "/" << t[2] << ": " << r.failure(2);
    EXPECT_GT(r.criteria.tsyn_ms, 0.5 * (t[0] + t[1] + t[2]));
  }
}

TEST(SyncShift, DurationsOutsideTheOptimizerBoxWork) {
  // Below 75 ms and above 250 ms: the shift is run and evaluated like any other.
  for (const auto& t :
       std::vector<std::vector<double>>{{60, 60, 60}, {50, 40, 50}, {300, 80, 300}, {100, 300, 100}, {200, 500, 400}}) {
    TraceRecorder rec;
    SyncShiftRun run = run_with(t[0], t[1], t[2]);
    const SyncShiftResult r = default_bench().run(run, rec);
    ASSERT_TRUE(r.completed(2)) << t[0] << "/" << t[1] << "/" << t[2] << ": " << r.failure(2);
    // The run covers the commanded trajectory plus the tail.
    EXPECT_NEAR(rec.shift_trace().time_s.back(), 1e-3 * (t[0] + t[1] + t[2] + 60.0), 1e-12);
    EXPECT_GT(r.criteria.tsyn_ms, 0.5 * (t[0] + t[1] + t[2]));
  }
}

TEST(SyncShift, AsmcAndPiTrackOnTheAmtPlantWithTheDefaultCalibrations) {
  // Noise-free, the default shift and the adaptability sweeps, fixed-window e_NRMS (eq. 3.20).
  // Thesis Table 3.7 / SPEC §9: the GA-tuned ASMC at 0.6 % on the default shift and at least
  // 2.5 x better than the PI. Asserted: every shift completes with both; the ASMC's mean over the
  // 11 cases below the PI baseline's of the shipped calibration, which the GA tuned on the same
  // cases (docs/TUNING.md: 0.62 against 0.71 %, a ratio of 0.87 — the 2.5 x of SPEC §9 is not
  // reached against a PI as well tuned as the ASMC), and at least 2.5 x below the hand-tuned PI's
  // (the start calibration's, as a trial-and-error PI); the default shift below 1 % (the tuned
  // default reaches 0.5-0.8 %; 1 % leaves room for a re-tune's spread).
  std::vector<TrackingCase> cases{{"default", SyncShiftRun{}}};
  for (const TrackingCase& c : adaptability_sweeps(SyncShiftRun{})) cases.push_back(c);
  const std::vector<TrackingRow> rows =
      compare_controllers(default_bench(), cases, {SyncController::Asmc, SyncController::Pi});
  for (const TrackingRow& r : rows) EXPECT_TRUE(r.completed) << controller_name(r.controller) << " " << r.case_name;
  const double asmc = mean_e_nrms_pct(rows, SyncController::Asmc);
  EXPECT_LT(asmc, mean_e_nrms_pct(rows, SyncController::Pi));
  double hand_tuned_pi = 0.0;
  for (const TrackingCase& c : cases) {
    SyncShiftRun run = c.run;
    run.calibration = actuator_calibration_for(SyncController::Pi, amtcal::tcu::hand_tuned_actuator_calibration());
    TraceRecorder rec;
    const SyncShiftResult r = default_bench().run(run, rec);
    ASSERT_TRUE(r.completed(2)) << c.name << ": " << r.failure(2);
    TrackingRow row;
    fixed_window_tracking(rec.shift_trace(), row);
    hand_tuned_pi += row.e_nrms_pct / static_cast<double>(cases.size());
  }
  EXPECT_LT(2.5 * asmc, hand_tuned_pi);
  for (const TrackingRow& r : rows) {
    if (r.controller == SyncController::Asmc && r.case_name == "default") {
      EXPECT_LT(r.e_nrms_pct, 1.0);
    }
  }
}

TEST(SyncShift, AdaptabilitySweepsTrackWithinWhatTheControllerReaches) {
  // Thesis Fig. 3.26-3.27: e_NRMS (eq. 3.20, fixed window) below 3 % on every sweep case with the
  // GA-tuned ASMC, every shift completing; the shortest post-synchronization of the t3 sweep is
  // harder to follow than the longest.
  std::vector<double> e3;
  for (const TrackingCase& c : adaptability_sweeps(SyncShiftRun{})) {
    TraceRecorder rec;
    const SyncShiftResult r = default_bench().run(c.run, rec);
    EXPECT_TRUE(r.completed(2)) << c.name << ": " << r.failure(2);
    TrackingRow row;
    fixed_window_tracking(rec.shift_trace(), row);
    EXPECT_LT(row.e_nrms_pct, 3.0) << c.name;
    if (c.run.t1_ms == 200.0) e3.push_back(row.e_nrms_pct);
  }
  ASSERT_EQ(e3.size(), 5U);
  EXPECT_GT(e3.front(), e3.back()) << "t3 80 ms against 233 ms";
}

TEST(SyncShift, Table63TrajectoriesAreOrderedFromReferenceToComfortOnTheSeat) {
  // Thesis §5.3 / Table 6.3: as tsyn rises from the reference over sport, middle and random to
  // comfort, D and jpos fall. The magnitudes are the simulated seat's, not the bench's (SPEC
  // §6.3). apos is asserted over the three picks (sport, middle, comfort): it stays near or below
  // zero because the road load (about -0.13 m/s^2 here) outweighs the synchronizing torque's push,
  // and random and comfort lie within 0.001 m/s^2 of each other. Every shift locks on the ring once
  // and the dogs meet with less than the evaluator's limit.
  std::vector<ShiftCriteria> c;
  for (const auto& t : table_6_3_trajectories()) {
    const SyncShiftResult r = default_bench().run(run_with(t[0], t[1], t[2]));
    ASSERT_TRUE(r.completed(2)) << t[0] << "/" << t[1] << "/" << t[2] << ": " << r.failure(2);
    EXPECT_EQ(r.ring_locks(), 1) << t[0] << "/" << t[1] << "/" << t[2];
    ASSERT_TRUE(r.criteria.dw_at_engagement_rad_s.has_value());
    EXPECT_LT(std::abs(*r.criteria.dw_at_engagement_rad_s), kMaxDwAtEngagementDefault_rad_s);
    c.push_back(r.criteria);
    std::printf("%g/%g/%g: tsyn %.1f ms D %.4f apos %.4f jpos %.3f jneg %.3f dw at dogs %.2f rad/s\n", t[0], t[1], t[2],
                r.criteria.tsyn_ms, r.criteria.D_m_s3, r.criteria.apos_m_s2, r.criteria.jpos_m_s3, r.criteria.jneg_m_s3,
                *r.criteria.dw_at_engagement_rad_s);
  }
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    EXPECT_LT(c[k].tsyn_ms, c[k + 1].tsyn_ms) << k;
    EXPECT_GT(c[k].D_m_s3, c[k + 1].D_m_s3) << k;
    EXPECT_GT(c[k].jpos_m_s3, c[k + 1].jpos_m_s3) << k;
  }
  EXPECT_GT(c[1].apos_m_s2, c[2].apos_m_s2);
  EXPECT_GT(c[2].apos_m_s2, c[4].apos_m_s2);
}

TEST(SyncShift, Table63TrajectoriesWithTheBenchOutputSpeedAccelerationOrderLikeTable63) {
  // Table 6.3 was measured on the bench with a derived from the output shaft speed (§6.2.2); the
  // same source here: a = r_v / i_0 * d(omega_out)/dt, 20 Hz low-passed. It sees the driveline's
  // torsional swing that the body and the seat smooth away. Magnitudes are this plant's (the
  // bench's output is a load motor, ours the vehicle), not Table 6.3's.
  // Asserted as tsyn rises: D falls over all five; apos, jpos and |jneg| fall over all but the
  // random trajectory. NOT asserted for random (docs/SCENARIOS.md, measured): its jpos (481 m/s^3)
  // lies above the middle pick's (420) because jpos follows t2, the duration of the speed ramp
  // the SMSC brakes along (t2 45, 84, 155, 182, 242 ms give jpos 1462, 829, 481, 420, 342), not
  // tsyn; and its |jneg| (1549) above the middle's (1457) because its slow t3 (209 ms) lets drag
  // turn the freed idler to 3.8 rad/s before the dogs meet (middle 2.2 rad/s).
  const EvaluationSettings seat = default_bench().evaluation_settings();
  ASSERT_TRUE(seat.output_speed_to_road_m_rad.has_value());
  EXPECT_DOUBLE_EQ(*seat.output_speed_to_road_m_rad, 0.271 / (60.0 / 18.0));  // r_v / i_0 (SPEC §3.9, Table A.1)
  EvaluationSettings bench = seat;
  bench.acceleration_source = AccelerationSource::OutputSpeed;
  std::vector<ShiftCriteria> c;
  for (const auto& t : table_6_3_trajectories()) {
    TraceRecorder rec;
    const SyncShiftResult r = default_bench().run(run_with(t[0], t[1], t[2]), rec);
    ASSERT_TRUE(r.completed(2)) << t[0] << "/" << t[1] << "/" << t[2] << ": " << r.failure(2);
    const ShiftCriteria o = evaluate_shift(rec.shift_trace(), bench);
    ASSERT_TRUE(o.shift_ok) << o.failure;
    // The phases do not depend on the acceleration source.
    EXPECT_EQ(o.tsyn_ms, r.criteria.tsyn_ms);
    c.push_back(o);
    std::printf("%g/%g/%g output speed: tsyn %.1f ms D %.4f apos %.4f jpos %.3f jneg %.3f\n", t[0], t[1], t[2],
                o.tsyn_ms, o.D_m_s3, o.apos_m_s2, o.jpos_m_s3, o.jneg_m_s3);
  }
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    EXPECT_LT(c[k].tsyn_ms, c[k + 1].tsyn_ms) << k;
    EXPECT_GT(c[k].D_m_s3, c[k + 1].D_m_s3) << k;
  }
  const std::vector<std::size_t> without_random{0, 1, 2, 4};
  for (std::size_t i = 0; i + 1 < without_random.size(); ++i) {
    const ShiftCriteria& a = c[without_random[i]];
    const ShiftCriteria& b = c[without_random[i + 1]];
    EXPECT_GT(a.apos_m_s2, b.apos_m_s2) << i;
    EXPECT_GT(a.jpos_m_s3, b.jpos_m_s3) << i;
    EXPECT_GT(std::abs(a.jneg_m_s3), std::abs(b.jneg_m_s3)) << i;
  }
  // An upshift: the synchronizing torque pushes the output forward (eq. 4.4, K = -1).
  EXPECT_GT(c[4].apos_m_s2, 0.0);
}

TEST(SyncShift, SameRunAndSeedGiveABitIdenticalTrace) {
  SyncShiftRun run;
  run.noise = true;
  run.seed = 7;
  TraceRecorder a({"all"}), b({"all"});
  default_bench().run(run, a);
  default_bench().run(SyncShiftRun{}, b);  // something else in between
  default_bench().run(run, b);
  const EvaluationSettings s = default_bench().evaluation_settings();
  EXPECT_EQ(a.csv(s), b.csv(s));
  // A fresh bench from the same setup reproduces it too.
  SyncShiftBench other(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  TraceRecorder c({"all"});
  other.run(run, c);
  EXPECT_EQ(a.csv(s), c.csv(s));
  // Another seed gives other noise.
  run.seed = 8;
  TraceRecorder d({"all"});
  default_bench().run(run, d);
  EXPECT_NE(a.csv(s), d.csv(s));
}

TEST(SyncShift, TraceRoundTripsThroughTheCsvFormatWithTheSameCriteria) {
  TraceRecorder rec({"all"});
  const SyncShiftResult r = default_bench().run(SyncShiftRun{}, rec);
  ASSERT_TRUE(r.completed(2)) << r.failure(2);
  const TraceFile f = parse_trace_csv(rec.csv(default_bench().evaluation_settings()), "sil.csv");
  const ShiftCriteria c = evaluate_shift(f.trace, f.settings);
  EXPECT_EQ(c.tsyn_ms, r.criteria.tsyn_ms);
  EXPECT_EQ(c.D_m_s3, r.criteria.D_m_s3);
  EXPECT_EQ(c.jneg_m_s3, r.criteria.jneg_m_s3);
  EXPECT_EQ(c.wear_J, r.criteria.wear_J);
  EXPECT_EQ(c.e_nrms_pct, r.criteria.e_nrms_pct);
}

TEST(SyncShift, UnknownSignalIsRejected) {
  EXPECT_THROW(TraceRecorder({"pcv3_current_A"}), std::invalid_argument);
  EXPECT_EQ(TraceRecorder({"all"}).extra_names(), TraceRecorder::available_signals());
  const std::vector<std::string> two{"pcv1_duty", "sync_stage"};
  EXPECT_EQ(TraceRecorder::parse_signal_list(" pcv1_duty,sync_stage ,"), two);
  // Columns come in the table's order whatever the order asked for.
  const std::vector<std::string> ordered{"sync_stage", "pcv1_duty"};
  EXPECT_EQ(TraceRecorder(two).extra_names(), ordered);
}

TEST(SyncShift, PlantFailureIsAClearErrorNotACrash) {
  amtcal::plant::PlantParams p = amtcal::plant::lupo_amt_parameters();
  p.pcv2.plunger_mass_kg = 0.0;  // non-finite right-hand side once the valve is driven
  try {
    SyncShiftBench bench(p, SyncBenchSetup{});
    const SyncShiftResult r = bench.run(SyncShiftRun{});
    ASSERT_TRUE(r.error.has_value());
    EXPECT_FALSE(r.completed(2));
    EXPECT_NE(r.failure(2).find("PCV2"), std::string::npos) << r.failure(2);
  } catch (const std::runtime_error& e) {
    // It may already fail while settling in neutral (both valves sit at their opening current).
    const std::string what = e.what();
    EXPECT_NE(what.find("plant failed at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("PCV2"), std::string::npos) << what;
  }
}

TEST(SyncShift, PlantFailureDuringTheShiftEndsTheRunWithTimeComponentAndFlag) {
  // A 1/2 synchronizer with a zero cone angle: T_R = F z (d/2) mu / sin(alpha) (eq. 2.8) is
  // infinite once the sleeve touches the ring, so the plant fails inside the shift, not before.
  amtcal::plant::PlantParams p = amtcal::plant::lupo_amt_parameters();
  p.gearbox.sync12.cone_half_angle_rad = 0.0;
  SyncShiftBench bench(p, SyncBenchSetup{});
  const SyncShiftResult r = bench.run(SyncShiftRun{});
  ASSERT_TRUE(r.error.has_value()) << "expected a plant failure";
  EXPECT_GT(r.error->time_s, 0.0);
  EXPECT_FALSE(r.error->component.empty());
  EXPECT_FALSE(r.completed(2));
  const std::string why = r.failure(2);
  EXPECT_NE(why.find("plant failed at t = "), std::string::npos) << why;
  EXPECT_NE(why.find(r.error->component), std::string::npos) << why;
  std::printf("%s\n", why.c_str());
}

TEST(SyncShift, CalibrationsWhoseConeHoldsAtItsCapacityComplete) {
  // Two GA tuning evaluations that failed with "more than 200 mode changes in one advance": the
  // synchronizer's cone at delta omega = 0 with the torque to hold at 0.999-1x its capacity, and
  // after a 350 N slam at 1.0002x (plant/src/sleeve_stages.cpp kConeBreakawayFactor,
  // kZeroSpeedOffset_rad_s). The same calibrations and trajectories now synchronize and engage.
  // (Both files carry asmc.locking_min_current_A = 0, the TCU they failed with.)
  struct Case {
    const char* file;
    double t1, t2, t3;
  };
  for (const Case& c : {Case{"tune_failure_cone_stick_slip.csv", 100, 80, 100},
                        Case{"tune_failure_cone_reversal_200_100_80.csv", 200, 100, 80}}) {
    const amtcal::calib::ActuatorCalibrationFile f =
        amtcal::calib::read_actuator_calibration_csv(std::string(AMTCAL_TEST_DATA_DIR) + "/" + c.file);
    SyncShiftRun run = run_with(c.t1, c.t2, c.t3);
    run.calibration = f.calibration;
    const SyncShiftResult r = default_bench().run(run);
    EXPECT_FALSE(r.error) << c.file << ": " << r.failure(2);
    EXPECT_TRUE(r.completed(2)) << c.file << ": " << r.failure(2);
    EXPECT_EQ(first_appearances(r.stage_sequence), (std::vector<int>{0, 1, 2, 3, 4, 5})) << c.file;
  }
}

namespace {

void expect_identical_criteria(const ShiftCriteria& a, const ShiftCriteria& b, const std::string& what) {
  ASSERT_TRUE(a.shift_ok) << what << ": " << a.failure;
  ASSERT_TRUE(b.shift_ok) << what << ": " << b.failure;
  EXPECT_EQ(a.t1_ms, b.t1_ms) << what;
  EXPECT_EQ(a.t2_ms, b.t2_ms) << what;
  EXPECT_EQ(a.t3_ms, b.t3_ms) << what;
  EXPECT_EQ(a.tsyn_ms, b.tsyn_ms) << what;
  EXPECT_EQ(a.D_m_s3, b.D_m_s3) << what;
  EXPECT_EQ(a.apos_m_s2, b.apos_m_s2) << what;
  EXPECT_EQ(a.jpos_m_s3, b.jpos_m_s3) << what;
  EXPECT_EQ(a.jneg_m_s3, b.jneg_m_s3) << what;
  EXPECT_EQ(a.wear_J, b.wear_J) << what;
  EXPECT_EQ(a.e_nrms_pct, b.e_nrms_pct) << what;
}

}  // namespace

// What the optimizer evaluates is what a TCU with that map cell does: the bench can take its
// (t1, t2, t3) through the TCU's own map lookup (shift_trajectory_durations, as tcu_step does), and
// that gives the same shift, bit for bit, as the bench commanding the cell's durations read from
// the map file compiled into this TCU.
TEST(SyncShift, AMapCellCompiledIntoTheTcuAndTheSameDurationsOnTheBenchGiveIdenticalCriteria) {
  const TrajectoryMapFile map = read_map_csv(AMTCAL_FIRST_TCU_MAP);
  if (map.gear_from != 1 || map.gear_to != 2 || map.kind != amtcal::tcu::ShiftKind::PowerUpshift) {
    GTEST_SKIP() << AMTCAL_FIRST_TCU_MAP << " is not a 1->2 power upshift map (AMTCAL_TCU_MAPS points elsewhere)";
  }
  // The bench's n1 at the trigger lies inside the first speed interval of the map; the thesis map
  // holds each mode constant over speed, so the cell is what the TCU reads there.
  const float n1 = default_bench().pre_shift().conditioning.last_good.input_shaft_speed_rpm;
  ASSERT_GE(n1, map.x_shift_speed_rpm.front());
  ASSERT_LE(n1, map.x_shift_speed_rpm[1]);
  for (const auto mode :
       {amtcal::tcu::DrivingMode::Comfort, amtcal::tcu::DrivingMode::Middle, amtcal::tcu::DrivingMode::Sport}) {
    const TrajectoryCell& low = map.at(mode, 0, 0);
    const TrajectoryCell& high = map.at(mode, 0, 1);
    ASSERT_EQ(low.t1_ms, high.t1_ms);
    ASSERT_EQ(low.t2_ms, high.t2_ms);
    ASSERT_EQ(low.t3_ms, high.t3_ms);
    SyncShiftRun through_map;
    through_map.from_maps =
        TrajectoryFromMaps{&amtcal::tcu::compiled_trajectory_maps(), amtcal::tcu::ShiftKind::PowerUpshift, mode, 0.0F};
    SyncShiftRun commanded;
    commanded.t1_ms = low.t1_ms;
    commanded.t2_ms = low.t2_ms;
    commanded.t3_ms = low.t3_ms;
    const SyncShiftResult a = default_bench().run(through_map);
    const SyncShiftResult b = default_bench().run(commanded);
    EXPECT_EQ(a.steps, b.steps);
    expect_identical_criteria(a.criteria, b.criteria, "mode " + std::to_string(static_cast<int>(mode)));
  }
  // No map for the shift (an overrun upshift): the calibration's default durations, as in tcu_step.
  SyncShiftRun unmapped;
  unmapped.from_maps =
      TrajectoryFromMaps{&amtcal::tcu::compiled_trajectory_maps(), amtcal::tcu::ShiftKind::OverrunUpshift,
                         amtcal::tcu::DrivingMode::Middle, 0.0F};
  const amtcal::tcu::TrajectoryParams defaults = amtcal::tcu::default_actuator_calibration().trajectory;
  SyncShiftRun fallback;
  fallback.t1_ms = defaults.t1_ms;
  fallback.t2_ms = defaults.t2_ms;
  fallback.t3_ms = defaults.t3_ms;
  expect_identical_criteria(default_bench().run(unmapped).criteria, default_bench().run(fallback).criteria,
                            "no map for the shift");
}
