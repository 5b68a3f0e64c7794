// The controller-tuning problem on the real SiL synchronizer shift (thesis §3.3.2): the GA coding
// of Table 3.2, the decision vector <-> calibration mapping, and a short GA run that must lower
// the position-tracking e_NRMS (eq. 3.20) of the hand-tuned calibration.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/calib/opt/batch_evaluator.hpp"
#include "amtcal/calib/opt/ga.hpp"
#include "amtcal/calib/problems/controller_tuning.hpp"
#include "amtcal/calib/sil/tracking_comparison.hpp"
#include "amtcal/plant/plant_params.hpp"

using namespace amtcal;
using namespace amtcal::calib;
using namespace amtcal::calib::opt;

namespace {

std::vector<TunedParameter> fsmpc_smc() {
  return {TunedParameter::from_table("asmc.fsmpc.c1_per_s"), TunedParameter::from_table("asmc.fsmpc.c2"),
          TunedParameter::from_table("asmc.fsmpc.law.lambda_pm"), TunedParameter::from_table("asmc.fsmpc.law.w_pm_s")};
}

ControllerTuningSpec stage1_spec() {
  ControllerTuningSpec spec;
  spec.parameters = fsmpc_smc();
  spec.base = tcu::hand_tuned_actuator_calibration();
  spec.base.asmc.smpc_enabled = false;  // §3.3.2 step 1: SMPC and fuzzy off
  spec.base.asmc.fuzzy_enabled = false;
  return spec;
}

}  // namespace

TEST(ControllerTuning, SmcChromosomeIs49BitsAndTheRuleBase294AsTable32) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  const ControllerTuningProblem smc(params, SyncBenchSetup{}, stage1_spec());
  // c1 [0, 400], c2 [0, 200], lambda [0, 100], W [0, 5000] at eps 0.1: 12 + 11 + 10 + 16 bits.
  EXPECT_EQ(smc.layout().chromosome_bits(), 49U);
  EXPECT_EQ(smc.objective_count(), 1U);
  ControllerTuningSpec rules = stage1_spec();
  rules.parameters.clear();
  rules.fuzzy_rules = true;
  const ControllerTuningProblem fuzzy(params, SyncBenchSetup{}, rules);
  EXPECT_EQ(fuzzy.layout().chromosome_bits(), 294U);
  EXPECT_EQ(fuzzy.dimension(), 98U);
}

TEST(ControllerTuning, DecisionVectorMapsOntoTheCalibrationAndBack) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  ControllerTuningSpec rules = stage1_spec();
  rules.parameters.clear();
  rules.fuzzy_rules = true;
  const ControllerTuningProblem fuzzy(params, SyncBenchSetup{}, rules);
  Vector x(98);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = static_cast<double>((k * 5) % 8);
  const tcu::ActuatorCalibration cal = fuzzy.calibration_for(x);
  EXPECT_EQ(cal.asmc.fuzzy.rules.dw_code[0][1], 5U);                    // rule k = 1 of dW
  EXPECT_EQ(cal.asmc.fuzzy.rules.dlambda_code[0][0], (49U * 5U) % 8U);  // rule k = 0 of dlambda is gene 49
  EXPECT_EQ(fuzzy.decision_of(cal), x);

  const ControllerTuningProblem smc(params, SyncBenchSetup{}, stage1_spec());
  const tcu::ActuatorCalibration c2 = smc.calibration_for({12.5, 3.0, 40.0, 1000.0});
  EXPECT_EQ(c2.asmc.fsmpc.c1_per_s, 12.5F);
  EXPECT_EQ(c2.asmc.fsmpc.law.w_pm_s, 1000.0F);
  EXPECT_EQ(c2.asmc.smsc.c1_per_s, tcu::hand_tuned_actuator_calibration().asmc.smsc.c1_per_s);  // untouched
  EXPECT_FALSE(c2.asmc.fuzzy_enabled);                                                          // the base's flags
}

TEST(ControllerTuning, RejectsInconsistentSpecs) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  ControllerTuningSpec twice = stage1_spec();
  twice.parameters.push_back(twice.parameters.front());
  EXPECT_THROW(ControllerTuningProblem(params, SyncBenchSetup{}, twice), std::invalid_argument);
  ControllerTuningSpec none = stage1_spec();
  none.parameters.clear();
  EXPECT_THROW(ControllerTuningProblem(params, SyncBenchSetup{}, none), std::invalid_argument);
  ControllerTuningSpec wide = stage1_spec();
  wide.parameters[0].max = 1000.0;  // the table allows [0, 400]
  EXPECT_THROW(ControllerTuningProblem(params, SyncBenchSetup{}, wide), std::invalid_argument);
  EXPECT_THROW(TunedParameter::from_table("asmc.fsmpc.c3"), std::invalid_argument);
}

TEST(ControllerTuning, ObjectiveIsTheTrackingComparisonsENrmsAsAFraction) {
  // Independent path: the tracking comparison's fixed-window e_NRMS (percent) of the same run.
  const plant::PlantParams params = plant::lupo_amt_parameters();
  const ControllerTuningSpec spec = stage1_spec();
  const ControllerTuningProblem p(params, SyncBenchSetup{}, spec);
  auto ev = p.make_evaluator();
  const Vector x = p.decision_of(spec.base);
  const Evaluation e = ev->evaluate(x);
  ASSERT_TRUE(e.ok) << e.failure;
  SyncShiftBench bench(params, SyncBenchSetup{});
  TraceRecorder rec;
  SyncShiftRun run;
  run.calibration = p.calibration_for(x);
  const SyncShiftResult r = bench.run(run, rec);
  ASSERT_TRUE(r.completed(2)) << r.failure(2);
  TrackingRow row;
  fixed_window_tracking(rec.shift_trace(), row);
  EXPECT_NEAR(e.objectives[0], row.e_nrms_pct / 100.0, 1e-12);
  EXPECT_GT(e.objectives[0], 0.0);
  EXPECT_LT(e.objectives[0], 1.0);  // a fraction, not percent
}

TEST(ControllerTuning, ValveEffortIsTheTotalVariationOfBothCurrentTargetsPerSecond) {
  // Independent path: the recorded current-target columns of the same run, summed by hand.
  const plant::PlantParams params = plant::lupo_amt_parameters();
  SyncShiftBench bench(params, SyncBenchSetup{});
  TraceRecorder rec({"pcv1_current_target_A", "pcv2_current_target_A"});
  const SyncShiftResult r = bench.run(SyncShiftRun{}, rec);
  ASSERT_TRUE(r.completed(2)) << r.failure(2);
  double variation_A = 0.0;
  for (std::size_t c = 0; c < 2; ++c) {
    const std::vector<double>& i = rec.extra_column(c);
    for (std::size_t k = 1; k < i.size(); ++k) variation_A += std::abs(i[k] - i[k - 1]);
  }
  EXPECT_NEAR(r.current_target_variation_A, variation_A, 1e-9 * variation_A);
  const double run_s = 1e-3 * static_cast<double>(r.steps);
  EXPECT_NEAR(r.current_target_variation_A_s(), variation_A / run_s, 1e-9 * variation_A / run_s);
  EXPECT_GT(variation_A, 1.0);  // the valves do move: at least 1 A of current-target travel
}

TEST(ControllerTuning, EffortWeightAddsPercentPerAmpPerSecondToTheObjective) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  ControllerTuningSpec spec = stage1_spec();
  TuningBenches benches{SyncShiftBench(params, SyncBenchSetup{}), {}};
  const TrackingScore plain = score_tracking(benches, spec.base, spec);
  spec.effort_weight_pct_per_A_s = 0.02;
  const TrackingScore weighted = score_tracking(benches, spec.base, spec);
  ASSERT_TRUE(plain.all_completed && weighted.all_completed) << weighted.failure;
  EXPECT_EQ(weighted.e_nrms, plain.e_nrms);  // the runs are the same
  EXPECT_EQ(weighted.effort_A_s, plain.effort_A_s);
  EXPECT_GT(plain.effort_A_s, 0.0);
  EXPECT_EQ(plain.objective, plain.e_nrms);  // weight 0: eq. 3.20 alone, as the thesis
  EXPECT_NEAR(weighted.objective, plain.e_nrms + 0.02 / 100.0 * plain.effort_A_s, 1e-15);
  spec.effort_weight_pct_per_A_s = -0.01;
  EXPECT_THROW(ControllerTuningProblem(params, SyncBenchSetup{}, spec), std::invalid_argument);
}

TEST(ControllerTuning, ShortGaRunLowersTheTrackingErrorOfTheHandTunedCalibration) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  const ControllerTuningSpec spec = stage1_spec();
  const ControllerTuningProblem p(params, SyncBenchSetup{}, spec);
  BatchEvaluator evaluator(p, 2);
  const Vector start = p.decision_of(spec.base);
  const double start_e = evaluator.evaluate_one(start).objectives[0];
  GaSettings g;
  g.population_size = 8;
  g.max_generations = 3;
  g.seed = 3;
  const GaResult r = run_ga(evaluator, p.layout(), g, {}, {start});
  EXPECT_EQ(r.failed_evaluations, 0U);
  // The start is in the initial population and truncation keeps the best: never worse. With the
  // SMC alone (SMPC and fuzzy off) the hand-tuned gains track badly; a few generations must find
  // a calibration with clearly less error.
  EXPECT_LT(r.best.objective, 0.5 * start_e) << "start " << start_e << " best " << r.best.objective;
  // The tuned calibration, run again on a fresh bench, completes the shift with that error.
  TuningBenches benches{SyncShiftBench(params, SyncBenchSetup{}), {}};
  const TrackingScore s = score_tracking(benches, p.calibration_for(r.best.x), spec);
  EXPECT_TRUE(s.all_completed) << s.failure;
  EXPECT_DOUBLE_EQ(s.objective, r.best.objective);
}

TEST(ControllerTuning, SameResultWithOneOrTwoThreads) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  const ControllerTuningProblem p(params, SyncBenchSetup{}, stage1_spec());
  GaSettings g;
  g.population_size = 4;
  g.max_generations = 1;
  g.seed = 11;
  BatchEvaluator one(p, 1), two(p, 2);
  const GaResult a = run_ga(one, p.layout(), g);
  const GaResult b = run_ga(two, p.layout(), g);
  EXPECT_EQ(a.best.x, b.best.x);
  EXPECT_EQ(a.best.objective, b.best.objective);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) EXPECT_EQ(a.history[i].mean_fitness, b.history[i].mean_fitness);
}

TEST(ControllerTuning, EngagementChecksAddNoPenaltyForAShiftThatLocksOnceAndAPenaltyForOneThatFails) {
  // The shipped calibration locks once in 2 -> 1: the check changes nothing but the run count.
  const plant::PlantParams params = plant::lupo_amt_parameters();
  ControllerTuningSpec spec = stage1_spec();
  spec.base = tcu::default_actuator_calibration();
  spec.cases = {TuningCase{}};
  SyncBenchSetup down;
  down.from_gear = 2;
  down.to_gear = 1;
  down.input_shaft_speed_rpm = 1600.0;
  spec.engagement_checks = {down};
  const ControllerTuningProblem p(params, SyncBenchSetup{}, spec);
  TuningBenches benches = p.make_benches();
  ASSERT_EQ(benches.checks.size(), 1U);
  const TrackingScore checked = score_tracking(benches, spec.base, spec);
  ASSERT_TRUE(checked.all_completed) << checked.failure;
  EXPECT_EQ(checked.extra_locks, 0);
  ControllerTuningSpec unchecked = spec;
  unchecked.engagement_checks.clear();
  TuningBenches alone{SyncShiftBench(params, SyncBenchSetup{}), {}};
  EXPECT_EQ(checked.objective, score_tracking(alone, spec.base, unchecked).objective);

  // Valves that never open leave the sleeve in neutral: the case and the check both fail, each
  // adding kIncompleteShiftPenalty (one case).
  tcu::ActuatorCalibration weak = spec.base;
  weak.asmc.valves.max_current_A = weak.asmc.valves.opening_current_A;
  const TrackingScore stuck = score_tracking(benches, weak, spec);
  EXPECT_FALSE(stuck.all_completed);
  EXPECT_NE(stuck.failure.find("1->2"), std::string::npos) << stuck.failure;
  EXPECT_NEAR(stuck.objective, stuck.e_nrms + 2.0 * kIncompleteShiftPenalty, 1e-12);  // the case and the check
}
