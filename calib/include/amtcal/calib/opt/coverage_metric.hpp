// Coverage of set B by set A, thesis eq. 5.16 (Zitzler's C-metric): the share of B weakly
// dominated by at least one member of A; 1 means A covers B entirely.
#ifndef AMTCAL_CALIB_OPT_COVERAGE_METRIC_HPP
#define AMTCAL_CALIB_OPT_COVERAGE_METRIC_HPP

#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// Δ(A, B) in [0, 1]; an empty B gives 1 (nothing is left uncovered).
double coverage(const std::vector<Vector>& a, const std::vector<Vector>& b);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_COVERAGE_METRIC_HPP
