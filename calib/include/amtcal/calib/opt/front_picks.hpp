// The three calibrations a driver-mode switch offers, picked from a 2-objective shift front
// (f[0] = D, the comfort criterion in m/s^3; f[1] = tsyn in ms, the sportiness criterion;
// both minimized, thesis eq. 5.1):
//   comfort = the non-dominated point with the smallest D,
//   sport   = the non-dominated point with the smallest tsyn,
//   middle  = the knee: of the other non-dominated points, the one with the largest signed
//             distance from the straight line joining the two ends, positive towards the
//             ideal point, with both objectives normalized to [0, 1] by the front's own ranges
//             (so the rule does not depend on units). On a convex front that is the point
//             that bulges most towards the ideal point; on a straight or concave one it is
//             still the point nearest the ideal side of the line.
// Ties: equal ends go to the lower index; a knee tie (within 1e-12) to the most balanced point
// (smallest |D' - tsyn'|), then the lower index. A front with only its two ends (or one
// point) has no knee: middle = comfort.
#ifndef AMTCAL_CALIB_OPT_FRONT_PICKS_HPP
#define AMTCAL_CALIB_OPT_FRONT_PICKS_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// The rule above in one sentence, written next to the picks in every output.
extern const char* const kFrontPickRule;

struct FrontPicks {
  std::size_t comfort = 0;  ///< index into the given set
  std::size_t middle = 0;
  std::size_t sport = 0;
  /// The knee's signed normalized distance from the end-to-end line (positive towards the ideal
  /// point; 0 on a straight front and when there is no knee, middle = comfort). The ends are
  /// (0, 1) and (1, 0) in normalized coordinates, so the value lies in [-1/sqrt(2), 1/sqrt(2)].
  double knee_distance = 0.0;
};

/// Picks from f (each a 2-vector {D, tsyn}); dominated members are never picked.
/// Throws std::invalid_argument if f is empty, a vector does not have two objectives, or a
/// value is not finite.
FrontPicks pick_front(const std::vector<Vector>& f);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_FRONT_PICKS_HPP
