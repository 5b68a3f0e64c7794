// NNIA, the nondominated neighbor immune algorithm (Gong, Jiao, Du, Bo, Evolutionary
// Computation 16(2), 2008): dominant population D (non-dominated, cut to nD by crowding),
// active population A (the nA least crowded of D), proportional cloning to about nC clones
// (eq. 5.7-5.8), each clone recombined by SBX with a random active antibody, polynomial
// mutation, D ← dominant(C' ∪ D).
#ifndef AMTCAL_CALIB_OPT_NNIA_HPP
#define AMTCAL_CALIB_OPT_NNIA_HPP

#include <cstddef>

#include "amtcal/calib/opt/moo_run.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"
#include "amtcal/calib/opt/sbx_crossover.hpp"

namespace amtcal::calib::opt {

struct NniaSettings {
  std::size_t n_dominant = 220;                    ///< Table 5.1 (paper: 100); also the initial population
  std::size_t n_active = 44;                       ///< §5.2 (paper: 20)
  std::size_t n_clones = 220;                      ///< §5.2 (paper: 100)
  SbxSettings crossover{1.0, 20.0};                ///< Table 5.1: crossover 1
  PolynomialMutationSettings mutation{0.0, 20.0};  ///< rate 1/n (Table 5.1: 1/3 with 3 variables)
  void validate() const;
  static NniaSettings paper();  ///< nD 100, nA 20, nC 100
};

MooResult nnia(BatchEvaluator& evaluator, const NniaSettings& settings, const RunControl& control);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_NNIA_HPP
