// Pareto archive utilities: reduce a set of individuals to its non-dominated members and
// merge sets, keeping one individual per distinct objective vector.
#ifndef AMTCAL_CALIB_OPT_PARETO_ARCHIVE_HPP
#define AMTCAL_CALIB_OPT_PARETO_ARCHIVE_HPP

#include <vector>

#include "amtcal/calib/opt/individual.hpp"

namespace amtcal::calib::opt {

/// The non-dominated members of pop in their original order; of several with identical
/// objective vectors only the first is kept.
std::vector<Individual> pareto_filter(const std::vector<Individual>& pop);

/// pareto_filter(a ∪ b), a's members first.
std::vector<Individual> pareto_merge(const std::vector<Individual>& a, const std::vector<Individual>& b);

/// The combined non-dominated objective vectors of several fronts (e.g. the reference set
/// P* of eq. 5.17: the non-dominated set of all runs).
std::vector<Vector> combined_front(const std::vector<std::vector<Vector>>& fronts);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_PARETO_ARCHIVE_HPP
