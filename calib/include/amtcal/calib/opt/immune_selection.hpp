// The population updates NNIA and MLIA share (thesis §5.1.2, steps 2 and 4).
#ifndef AMTCAL_CALIB_OPT_IMMUNE_SELECTION_HPP
#define AMTCAL_CALIB_OPT_IMMUNE_SELECTION_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/individual.hpp"

namespace amtcal::calib::opt {

/// Step 2: the dominant (non-dominated, one per distinct objective vector) antibodies of b;
/// if more than n_dominant, the first n_dominant in descending crowding distance (eq. 5.5-5.6).
std::vector<Individual> update_dominant(const std::vector<Individual>& b, std::size_t n_dominant);

/// Step 4: the n_active least crowded members of the dominant population (all if fewer).
std::vector<Individual> select_active(const std::vector<Individual>& dominant, std::size_t n_active);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_IMMUNE_SELECTION_HPP
