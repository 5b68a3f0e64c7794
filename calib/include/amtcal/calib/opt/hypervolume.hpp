// Hypervolume (S-metric) of a set of objective vectors with respect to a reference point,
// all objectives minimized: the Lebesgue measure of the region dominated by the set and
// bounded by the reference point. Exact: a sweep in 2-D; slicing objectives (HSO, While et
// al. 2006) down to the 2-D sweep in more dimensions (fine for fronts of a few hundred
// points in 3-D).
#ifndef AMTCAL_CALIB_OPT_HYPERVOLUME_HPP
#define AMTCAL_CALIB_OPT_HYPERVOLUME_HPP

#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// Points not strictly better than the reference in every objective contribute nothing.
double hypervolume(const std::vector<Vector>& points, const Vector& reference);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_HYPERVOLUME_HPP
