// Scoring a set of runs of several algorithms on one problem (thesis §5.2, Fig. 5.13-5.14,
// Table 5.2): per run the evaluations, hypervolume, IGD, convergence (eq. 5.17-5.18) against
// the combined non-dominated set of all runs, coverage and wall time.
#ifndef AMTCAL_CALIB_OPT_MOO_COMPARISON_HPP
#define AMTCAL_CALIB_OPT_MOO_COMPARISON_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "amtcal/calib/opt/moo_run.hpp"

namespace amtcal::calib::opt {

struct ComparisonRun {
  std::string problem;
  std::uint64_t seed = 0;
  MooResult result;
  double wall_s = 0.0;
};

struct ComparisonRow {
  std::string algorithm;
  std::string problem;
  std::uint64_t seed = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t simulations = 0;  ///< distinct decision points among the evaluations
  double hypervolume = 0.0;       ///< w.r.t. the reference point given to score_runs
  double igd = -1.0;              ///< against the analytic front; -1 without one
  double convergence = 0.0;       ///< eq. 5.18 against P*, the non-dominated set of all runs given
  /// Δ(A, O), eq. 5.16: the share of the other algorithms' final points (same problem and
  /// seed) that this run's final front weakly dominates; -1 if there are no others.
  double coverage = -1.0;
  double wall_s = 0.0;
};

/// All runs must be of one problem (with objective vectors of one size). analytic_front may
/// be empty (no IGD).
std::vector<ComparisonRow> score_runs(const std::vector<ComparisonRun>& runs, const Vector& reference_point,
                                      const std::vector<Vector>& analytic_front);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_MOO_COMPARISON_HPP
