// Accuracy guard for the plant's integrator settings (docs/MODEL.md §7): the thesis's middle
// trajectory pick (92, 182, 84) ms, ASMC, run in the closed loop with the production solver
// settings and with a tight reference (relative tolerance 1e-6, every absolute tolerance x 0.01,
// same method), must give the same shift-quality criteria within what the criteria resolve.
//
// Tolerances (why these): the calibration has to tell the thesis's trajectory picks apart, and
// the closed loop itself does not resolve some criteria better than the reference does:
// * tsyn 3 ms: three TCU steps; the picks differ by > 100 ms (sport 214, middle 329, comfort 607).
// * D and Wear 3 %: integrals over the shift; the neighbouring picks differ by 40-70 % (D) and
//   6 % (Wear, middle against sport), so 3 % keeps them apart.
// * jpos 10 %, apos 15 % (of the reference's value, at least 0.01 m/s2 for apos): peak values of the
//   seat acceleration (20 Hz low-pass, 1 ms samples) and of its difference quotient; jpos of the
//   middle and comfort picks differ by 33 %.
// * jneg 40 %: the steepest fall in t3 follows the timing of the dog engagement to the
//   microsecond; even the reference is not converged (rtol 1e-6 against 1e-7: -3.98 against
//   -4.56 m/s3), so only a gross error is detectable.
// * e_NRMS 0.2 percentage points: the thesis's sweep criterion is "below 3 %"; the reference
//   moves by 0.13 points from rtol 1e-6 to 1e-7.
// Measured (docs/MODEL.md §7.1): the production settings (ARKODE ESDIRK) stay inside all bands;
// CVODE BDF with the same tolerances misses jpos by 57 %, apos by a factor 2 and Wear by 4 %.
// The shift has more than one outcome under small perturbations (the sleeve's rebound from the
// ring): if this test trips after a change elsewhere, check the criteria at a tighter tolerance
// before widening a band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "amtcal/calib/sync_shift.hpp"

using namespace amtcal;
using namespace amtcal::calib;

namespace {

ShiftCriteria middle_pick_criteria(const plant::PlantParams& params) {
  SyncShiftBench bench(params, SyncBenchSetup{});
  const SyncShiftResult r = bench.run(SyncShiftRun{});  // (92, 182, 84) ms, ASMC, no noise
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

TEST(SilSolverAccuracy, MiddlePickCriteriaOfTheProductionSettingsMatchATightReference) {
  const plant::PlantParams production = plant::lupo_amt_parameters();
  ASSERT_NEAR(production.solver.relative_tolerance, 1e-4, 1e-12);  // the thesis's DASSL tolerance
  const ShiftCriteria c = middle_pick_criteria(production);
  const ShiftCriteria ref = middle_pick_criteria(reference_params());
  ASSERT_TRUE(c.shift_ok) << c.failure;
  ASSERT_TRUE(ref.shift_ok) << ref.failure;

  EXPECT_NEAR(c.tsyn_ms, ref.tsyn_ms, 3.0);
  expect_relative(c.D_m_s3, ref.D_m_s3, 0.03, "D");
  expect_relative(c.jpos_m_s3, ref.jpos_m_s3, 0.10, "jpos");
  EXPECT_NEAR(c.apos_m_s2, ref.apos_m_s2, std::max(0.01, 0.15 * std::abs(ref.apos_m_s2)));
  expect_relative(c.jneg_m_s3, ref.jneg_m_s3, 0.40, "jneg");
  ASSERT_TRUE(c.wear_J.has_value() && ref.wear_J.has_value());
  expect_relative(*c.wear_J, *ref.wear_J, 0.03, "Wear");
  ASSERT_TRUE(c.e_nrms_pct.has_value() && ref.e_nrms_pct.has_value());
  EXPECT_NEAR(*c.e_nrms_pct, *ref.e_nrms_pct, 0.2);
}
