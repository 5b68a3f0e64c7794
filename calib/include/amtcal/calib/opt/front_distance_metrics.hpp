// Distance-based quality metrics of an obtained front A against a reference front:
//  * IGD (inverted generational distance, Coello & Sierra 2004; Zhang et al. 2008): the mean
//    over the reference points of the Euclidean distance to the nearest point of A, in
//    objective space, not normalized;
//  * convergence C(A), thesis eq. 5.17-5.18: the mean over A of the distance to the nearest
//    point of the reference set P*, each objective normalized by P*'s range (eq. 5.17).
#ifndef AMTCAL_CALIB_OPT_FRONT_DISTANCE_METRICS_HPP
#define AMTCAL_CALIB_OPT_FRONT_DISTANCE_METRICS_HPP

#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// Requires a non-empty obtained set (std::invalid_argument otherwise).
double igd(const std::vector<Vector>& obtained, const std::vector<Vector>& reference);

/// eq. 5.18; an objective with zero range in P* is not normalized (divided by 1).
double convergence_metric(const std::vector<Vector>& obtained, const std::vector<Vector>& reference_set);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_FRONT_DISTANCE_METRICS_HPP
