// Non-dominated sorting (Deb et al. 2002, "fast non-dominated sort"): the fronts F1, F2, ...
// of a set of objective vectors, each front a list of indices in ascending index order.
#ifndef AMTCAL_CALIB_OPT_NONDOMINATED_SORT_HPP
#define AMTCAL_CALIB_OPT_NONDOMINATED_SORT_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// All fronts; fronts[0] holds the non-dominated vectors. Equal vectors share a front.
std::vector<std::vector<std::size_t>> nondominated_fronts(const std::vector<Vector>& f);

/// Only the first front (the dominant antibodies of §5.1.1), ascending indices.
std::vector<std::size_t> nondominated_indices(const std::vector<Vector>& f);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_NONDOMINATED_SORT_HPP
