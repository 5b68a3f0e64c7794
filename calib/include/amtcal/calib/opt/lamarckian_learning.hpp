// Lamarckian learning of MLIA (thesis §5.1.4, Fig. 5.7-5.9, eq. 5.9-5.10): each clone is
// improved on its own Chebyshev scalarization and the improved decision vector replaces it.
//
// Hand-written line search (Fig. 5.7-5.8), in decision space normalized to [0, 1] per
// variable so that the step ratio and the smallest step are scale-free:
//  * weights λ from the clone (equal weighted deviations), z* the running ideal point;
//  * d_init = unit vector from the clone towards a uniform random point of the box;
//    P_rand = c + h d_init; d = d_init if P_rand dominates c, else −d_init (SPEC §6.2);
//    P1 = c + h d (P1 = P_rand when d is kept: no second evaluation);
//  * the search table holds (position, g): [P_rand at −h when reversed and probe_in_table],
//    c at 0, P1 at h;
//    then h doubles and Pnew = last + h d is appended until the last three values form a
//    hollow (middle strictly lowest), at most max_direction_steps new points; a step that
//    would leave the box is cut at the box, and the search ends there;
//  * refinement (Fig. 5.9, method powell): quadratic interpolation through the three hollow
//    points, the new point joins, the worst of the four is dropped; repeat until the new
//    point is closer than min_step to the best previous one, max_interpolations is reached,
//    or the parabola is no longer convex;  method hollow_middle (original MLIA, assumed)
//    takes the hollow's middle point without interpolation;
//  * the result is the evaluated point with the lowest g; it replaces the clone only if its
//    g is lower than the clone's (no hollow within the limits: the best point found, which
//    may be the clone itself).
// NLopt methods run LN_BOBYQA or LN_PRAXIS on the same g in the normalized box, started at
// the clone with initial step h, at most nlopt_max_evaluations evaluations per clone.
//
// All clones advance together: each round evaluates one point per still-searching clone as
// one batch (parallel, and identical for any thread count). The NLopt methods are serial.
#ifndef AMTCAL_CALIB_OPT_LAMARCKIAN_LEARNING_HPP
#define AMTCAL_CALIB_OPT_LAMARCKIAN_LEARNING_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/moo_run.hpp"

namespace amtcal::calib::opt {

enum class LocalSearchMethod { none, hollow_middle, powell, nlopt_bobyqa, nlopt_praxis };

struct LocalSearchSettings {
  LocalSearchMethod method = LocalSearchMethod::powell;
  double step_ratio = 0.02;                ///< Table 5.1 text: h = ratio × min distance in A
  std::size_t max_direction_steps = 10;    ///< max iterations of the one-direction search
  std::size_t max_interpolations = 5;      ///< max local-search (interpolation) iterations
  double min_step = 0.001;                 ///< smallest step and interpolation accuracy (normalized)
  std::size_t nlopt_max_evaluations = 20;  ///< per clone, NLopt methods only
  /// When d_init is reversed, P_rand (at −h) enters the search table (our reading); false is
  /// Fig. 5.7 literally: the table starts with c and P1 only.
  bool probe_in_table = true;
  void validate() const;
};

struct LearningStats {
  std::size_t improved = 0;  ///< clones replaced by a better point
  std::size_t hollows = 0;   ///< clones for which a hollow was found
  std::uint64_t evaluations = 0;
};

/// Improves clones in place; evaluations go through ctx (counted, budgeted: when the budget
/// ends the searches stop and keep what they found).
LearningStats lamarckian_learning(RunContext& ctx, std::vector<Individual>& clones,
                                  const std::vector<Individual>& active, const LocalSearchSettings& settings);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_LAMARCKIAN_LEARNING_HPP
