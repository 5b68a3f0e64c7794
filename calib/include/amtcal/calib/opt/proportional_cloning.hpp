// Proportional cloning (thesis eq. 5.7-5.8, NNIA): active antibody i gets
// q_i = ceil(nc * I_i / sum_j I_j) clones, I the crowding distance with boundary values set
// to twice the largest finite one (finite_crowding_distance).
#ifndef AMTCAL_CALIB_OPT_PROPORTIONAL_CLONING_HPP
#define AMTCAL_CALIB_OPT_PROPORTIONAL_CLONING_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/individual.hpp"

namespace amtcal::calib::opt {

/// Clone counts q_i (eq. 5.8). The ceiling is taken with a tolerance of 1e-9 (SPEC §6.2:
/// in floating point 20*2.4/8 is 6.000000000000001 and would give 7); every antibody gets at
/// least one clone (q_i = 1 means "not cloned", §5.1.3).
std::vector<std::size_t> clone_counts(const Vector& finite_crowding, std::size_t nc);

/// The clone population (eq. 5.7): q_i copies of active[i], in order. parent[k] receives the
/// index in `active` of clone k.
std::vector<Individual> proportional_clones(const std::vector<Individual>& active, std::size_t nc,
                                            std::vector<std::size_t>* parent = nullptr);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_PROPORTIONAL_CLONING_HPP
