// Crowding distance of a set of objective vectors, thesis eq. 5.5-5.6 (NNIA, NSGA-II): per
// objective, the gap between a vector's two neighbours in sorted order, normalized by the
// objective's range and summed; the first and the last in each objective's order are
// boundaries (infinite). For distinct values this is eq. 5.6 exactly; for ties (which eq. 5.6
// leaves open: it would make every vector tied at an extreme a boundary, e.g. all DTLZ2
// points with x1 = 0) it is Deb's sorted-neighbour form with ties in index order.
#ifndef AMTCAL_CALIB_OPT_CROWDING_DISTANCE_HPP
#define AMTCAL_CALIB_OPT_CROWDING_DISTANCE_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// eq. 5.5-5.6; boundary values are +infinity.
Vector crowding_distance(const std::vector<Vector>& f);

/// eq. 5.5-5.6 with every infinite value replaced by twice the largest finite one (NNIA,
/// thesis §5.1.3); if no value is finite (e.g. two points in 2-D) all become 1, i.e. equal.
Vector finite_crowding_distance(const std::vector<Vector>& f);

/// Indices of the n largest values of `distance`, in descending order of distance; ties keep
/// the lower index first, so the choice is deterministic. n larger than the set takes all.
std::vector<std::size_t> least_crowded(const Vector& distance, std::size_t n);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_CROWDING_DISTANCE_HPP
