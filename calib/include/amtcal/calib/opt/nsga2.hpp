// NSGA-II (Deb, Pratap, Agarwal, Meyarivan 2002): binary tournament on (rank, crowding),
// SBX and polynomial mutation, elitist (mu + mu) survival by non-dominated sorting and
// crowding distance.
#ifndef AMTCAL_CALIB_OPT_NSGA2_HPP
#define AMTCAL_CALIB_OPT_NSGA2_HPP

#include <cstddef>

#include "amtcal/calib/opt/moo_run.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"
#include "amtcal/calib/opt/sbx_crossover.hpp"

namespace amtcal::calib::opt {

struct Nsga2Settings {
  std::size_t population = 220;                    ///< Table 5.1 (even: children come in pairs)
  SbxSettings crossover{0.9, 20.0};                ///< Table 5.1: crossover 0.9
  PolynomialMutationSettings mutation{0.1, 20.0};  ///< Table 5.1: mutation 0.1 per variable
  void validate() const;                           ///< throws std::invalid_argument
  /// Deb 2002's own settings: population 100, crossover 0.9, mutation 1/n, η 20 both.
  static Nsga2Settings paper();
};

MooResult nsga2(BatchEvaluator& evaluator, const Nsga2Settings& settings, const RunControl& control);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_NSGA2_HPP
