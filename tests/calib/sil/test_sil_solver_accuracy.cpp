// Accuracy guard for the plant's integrator settings (docs/MODEL.md §7): the thesis's three
// trajectory picks, ASMC with the default calibration, run in the closed loop with the
// production solver settings (rtol 1e-4, the thesis's DASSL tolerance) and with a tight
// reference (rtol 1e-6, every absolute tolerance x 0.01, same method) must give the same
// shift-quality criteria within what the calibration needs to tell the picks apart.
//
// Tolerances (why these): neighbouring picks differ by > 100 ms in tsyn, 40-70 % in D, a factor
// 1.2-2 in jpos and 0.01-0.08 m/s^2 in apos (middle against comfort is the narrow pair; with the
// shipped calibration production and reference agree there to 4 % and 0.002 m/s^2, and
// SyncShift.Table63TrajectoriesAreOrderedFromReferenceToComfortOnTheSeat asserts the order):
// * tsyn 5 ms (five TCU steps): the post-synchronization starts at the detected synchronization,
//   and the released sleeve's run into the gear during a long t3 (comfort pick, t3 227 ms) differs
//   by 3.4 ms between the two tolerances while t1 and t2 agree within 0.4 ms; D and Wear 3 %
//   (integrals over the shift);
// * jpos 20 %, apos 0.02 m/s^2 or 15 %: peak values of the seat acceleration (20 Hz low-pass,
//   1 ms samples) and of its difference quotient.
// Not asserted: jneg (the steepest fall in t3 follows the dog engagement to the microsecond;
// sport pick: production -7.2, reference -5.4 m/s^3) and the tracking e_NRMS after the shift.
// The closed loop is sensitive at the um level (docs/BUSES.md,
// "Lock-step comparison"): if this test trips after a change elsewhere, look at the criteria at
// a tighter tolerance before widening a band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "amtcal/calib/sil/sync_shift.hpp"

using namespace amtcal;
using namespace amtcal::calib;

namespace {

ShiftCriteria pick_criteria(const plant::PlantParams& params, double t1, double t2, double t3) {
  SyncShiftBench bench(params, SyncBenchSetup{});
  SyncShiftRun run;
  run.t1_ms = t1;
  run.t2_ms = t2;
  run.t3_ms = t3;
  const SyncShiftResult r = bench.run(run);
  EXPECT_TRUE(r.completed(2)) << r.failure(2);
  return r.criteria;
}

plant::PlantParams reference_params() {
  plant::PlantParams p = plant::lupo_amt_parameters();
  p.solver.relative_tolerance = 1e-6;
  p.solver.absolute_tolerance_scale = 0.01;
  return p;
}

void expect_relative(double value, double reference, double tolerance, const char* name) {
  EXPECT_LE(std::abs(value - reference), tolerance * std::abs(reference))
      << name << ": production " << value << ", reference " << reference << " (tolerance " << 100.0 * tolerance
      << " %)";
}

}  // namespace

TEST(SilSolverAccuracy, PickCriteriaOfTheProductionSettingsMatchATightReference) {
  const plant::PlantParams production = plant::lupo_amt_parameters();
  ASSERT_NEAR(production.solver.relative_tolerance, 1e-4, 1e-12);
  for (const auto& t : std::vector<std::vector<double>>{{76, 84, 82}, {92, 182, 84}, {216, 242, 227}}) {
    SCOPED_TRACE(std::to_string(t[0]) + "/" + std::to_string(t[1]) + "/" + std::to_string(t[2]) + " ms");
    const ShiftCriteria c = pick_criteria(production, t[0], t[1], t[2]);
    const ShiftCriteria ref = pick_criteria(reference_params(), t[0], t[1], t[2]);
    ASSERT_TRUE(c.shift_ok) << c.failure;
    ASSERT_TRUE(ref.shift_ok) << ref.failure;
    std::printf("%g/%g/%g production / reference: tsyn %.2f/%.2f D %.4f/%.4f jpos %.3f/%.3f apos %.4f/%.4f\n", t[0],
                t[1], t[2], c.tsyn_ms, ref.tsyn_ms, c.D_m_s3, ref.D_m_s3, c.jpos_m_s3, ref.jpos_m_s3, c.apos_m_s2,
                ref.apos_m_s2);
    std::printf("phases t1 %.2f/%.2f t2 %.2f/%.2f t3 %.2f/%.2f\n", c.t1_ms, ref.t1_ms, c.t2_ms, ref.t2_ms, c.t3_ms,
                ref.t3_ms);
    EXPECT_NEAR(c.tsyn_ms, ref.tsyn_ms, 5.0);
    expect_relative(c.D_m_s3, ref.D_m_s3, 0.03, "D");
    expect_relative(c.jpos_m_s3, ref.jpos_m_s3, 0.20, "jpos");
    EXPECT_NEAR(c.apos_m_s2, ref.apos_m_s2, std::max(0.02, 0.15 * std::abs(ref.apos_m_s2)));
    ASSERT_TRUE(c.wear_J.has_value() && ref.wear_J.has_value());
    expect_relative(*c.wear_J, *ref.wear_J, 0.03, "Wear");
  }
}
