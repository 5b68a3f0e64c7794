// A synchronizer shift that stops once evaluated (SyncShiftRun::stop_once_evaluated, set by the
// optimizers' shift problems, the campaign's pick re-runs and the benchmark) must give exactly
// the criteria of the full run (trajectory plus tail): the evaluator reads nothing after the
// sample following t_end, and the shortened run is the full run's beginning, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "amtcal/calib/problems/controller_tuning.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/calib/sil/tracking_comparison.hpp"
#include "criteria_equality.hpp"
#include "sync_run.hpp"

using namespace amtcal::calib;

namespace {

struct EarlyStopCase {
  std::string name;
  SyncShiftRun run;
  SyncBenchSetup setup;
};

// A run that stops once evaluated.
SyncShiftRun run_with(double t1, double t2, double t3) {
  SyncShiftRun r = amtcal::calib::testing::run_with(t1, t2, t3);
  r.stop_once_evaluated = true;
  return r;
}

std::vector<EarlyStopCase> cases() {
  std::vector<EarlyStopCase> out{
      {"sport pick", run_with(76, 84, 82), {}},
      {"middle pick", run_with(92, 182, 84), {}},
      {"comfort pick", run_with(216, 242, 227), {}},
      {"short, outside the box", run_with(50, 40, 50), {}},
      {"long, the thesis's real-time test", run_with(200, 500, 400), {}},
  };
  SyncShiftRun noisy = run_with(92, 182, 84);
  noisy.noise = true;
  noisy.seed = 7;
  out.push_back({"middle pick with sensor noise", noisy, {}});
  SyncShiftRun pi = run_with(92, 182, 84);
  pi.controller = SyncController::Pi;
  out.push_back({"middle pick, PI", pi, {}});
  SyncBenchSetup down;
  down.from_gear = 3;
  down.to_gear = 2;
  down.input_shaft_speed_rpm = 1800.0;
  out.push_back({"3->2 downshift", run_with(92, 182, 84), down});
  SyncShiftRun early;
  early.stop_once_evaluated = true;
  for (const TrackingCase& c : adaptability_sweeps(early)) out.push_back({c.name, c.run, {}});
  return out;
}

void expect_prefix(const std::vector<double>& shorter, const std::vector<double>& longer, const char* column) {
  ASSERT_LT(shorter.size(), longer.size()) << column;
  for (std::size_t i = 0; i < shorter.size(); ++i) ASSERT_EQ(shorter[i], longer[i]) << column << " sample " << i;
}

}  // namespace

TEST(SyncShiftEarlyStop, StoppingOnceEvaluatedGivesTheFullRunsCriteriaBitForBit) {
  for (const EarlyStopCase& c : cases()) {
    SCOPED_TRACE(c.name);
    SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), c.setup);
    SyncShiftRun full_run = c.run;
    full_run.stop_once_evaluated = false;
    TraceRecorder full_trace, early_trace;
    const SyncShiftResult full = bench.run(full_run, full_trace);
    const SyncShiftResult early = bench.run(c.run, early_trace);
    ASSERT_TRUE(full.completed(c.setup.to_gear)) << full.failure(c.setup.to_gear);
    ASSERT_TRUE(early.completed(c.setup.to_gear)) << early.failure(c.setup.to_gear);
    amtcal::test::expect_identical_criteria(full.criteria, early.criteria);
    EXPECT_EQ(early.final_engaged_gear, c.setup.to_gear);
    // The bench's acceleration source reads one sample further (a central difference of the
    // output speed before the jerk's): still inside the margin.
    EvaluationSettings bench_source = bench.evaluation_settings();
    bench_source.acceleration_source = AccelerationSource::OutputSpeed;
    amtcal::test::expect_identical_criteria(evaluate_shift(full_trace.shift_trace(), bench_source),
                                            evaluate_shift(early_trace.shift_trace(), bench_source));

    // The early run is the full run's beginning and ends kEvaluatedMargin_ms (+ the sample
    // grid) after t_end; the full run covers the trajectory and the tail.
    const ShiftTrace& e = early_trace.shift_trace();
    const ShiftTrace& f = full_trace.shift_trace();
    expect_prefix(e.time_s, f.time_s, "time_s");
    expect_prefix(e.gear_position_mm, f.gear_position_mm, "gear_position_mm");
    expect_prefix(e.seat_accel_m_s2, f.seat_accel_m_s2, "seat_accel_m_s2");
    expect_prefix(e.sync_speed_difference_rad_s, f.sync_speed_difference_rad_s, "sync_speed_difference_rad_s");
    EXPECT_GE(e.time_s.back(), early.criteria.t_end_s + 1e-3 * kEvaluatedMargin_ms);
    EXPECT_LT(e.time_s.back(), early.criteria.t_end_s + 1e-3 * (kEvaluatedMargin_ms + 1) + 1e-12);
    EXPECT_NEAR(f.time_s.back(), 1e-3 * (std::ceil(c.run.t1_ms + c.run.t2_ms + c.run.t3_ms) + c.run.tail_ms), 1e-12);
    EXPECT_LT(early.steps, full.steps);
  }
}

TEST(SyncShiftEarlyStop, AShiftThatNeverReachesTheEndPositionRunsToTheEndOfItsTail) {
  // t2 = t3 = 1 ms and no tail: the run ends 94 ms after the trigger, before the ring has
  // synchronized and let the sleeve into the gear, with or without the early stop, and both
  // report the same failure.
  SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  SyncShiftRun cut = run_with(92, 1, 1);
  cut.tail_ms = 0;
  const SyncShiftResult early = bench.run(cut);
  cut.stop_once_evaluated = false;
  const SyncShiftResult full = bench.run(cut);
  EXPECT_FALSE(early.completed(2));
  EXPECT_EQ(early.failure(2), full.failure(2));
  EXPECT_EQ(early.steps, full.steps);
  EXPECT_EQ(early.steps, 92 + 1 + 1);
}

TEST(SyncShiftEarlyStop, FixedWindowTrackingStillCoversTheWholeTrajectoryAndTail) {
  // The tracking comparison (Tables 3.6/3.7) and the GA's objective score eq. 3.20 over the whole
  // recorded run, not the evaluator's t_begin..t_end: they must not stop once evaluated. The
  // independent figure: fixed_window_tracking of a full run; an early-stopped run differs.
  SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), SyncBenchSetup{});
  SyncShiftRun full_run = run_with(92, 182, 84);
  full_run.stop_once_evaluated = false;
  TraceRecorder full_trace, early_trace;
  ASSERT_TRUE(bench.run(full_run, full_trace).completed(2));
  ASSERT_TRUE(bench.run(run_with(92, 182, 84), early_trace).completed(2));
  TrackingRow full, early;
  fixed_window_tracking(full_trace.shift_trace(), full);
  fixed_window_tracking(early_trace.shift_trace(), early);
  ASSERT_NE(full.e_nrms_pct, early.e_nrms_pct) << "the two windows must differ for this test to mean something";

  const std::vector<TrackingRow> rows =
      compare_controllers(bench, {{"default", run_with(92, 182, 84)}}, {SyncController::Asmc});
  ASSERT_EQ(rows.size(), 1U);
  EXPECT_EQ(rows[0].e_nrms_pct, full.e_nrms_pct);
  EXPECT_EQ(rows[0].e_rms_mm, full.e_rms_mm);

  opt::ControllerTuningSpec spec;
  spec.base = actuator_calibration_for(SyncController::Asmc);
  opt::TuningBenches benches{SyncShiftBench(amtcal::plant::lupo_amt_parameters(), bench.setup(), bench.pre_shift()),
                             {}};
  const opt::TrackingScore score = opt::score_tracking(benches, spec.base, spec);
  EXPECT_EQ(score.e_nrms, full.e_nrms_pct / 100.0);
}
