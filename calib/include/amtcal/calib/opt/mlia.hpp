// MLIA, the multi-objective Lamarckian immune algorithm (thesis §5.1, Fig. 5.4): NNIA's
// dominant/active/clone populations and proportional cloning, Lamarckian learning of every
// clone on its Chebyshev scalarization, one-point recombination of each clone with a random
// active antibody, then hypermutation:
//  * enhanced MLIA (the default): Powell quadratic-interpolation refinement and GP-HM
//    (eq. 5.11-5.15), the antibody's fitness in eq. 5.14 being its parent's crowding distance
//    in A with boundary values as in cloning (SPEC §6.2);
//  * original MLIA (MliaSettings::original()): static polynomial hypermutation, rate 1/n
//    (1/3 for the shift problem) and the line search without interpolation (assumed);
//  * local_search.method = nlopt_bobyqa / nlopt_praxis: NLopt instead of the Powell step.
#ifndef AMTCAL_CALIB_OPT_MLIA_HPP
#define AMTCAL_CALIB_OPT_MLIA_HPP

#include <cstddef>
#include <string>

#include "amtcal/calib/opt/gp_hm_mutation.hpp"
#include "amtcal/calib/opt/lamarckian_learning.hpp"
#include "amtcal/calib/opt/moo_run.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"

namespace amtcal::calib::opt {

enum class HypermutationMode { gp_hm, static_polynomial };

struct MliaSettings {
  std::size_t n_dominant = 220;        ///< Table 5.1; also the initial population
  std::size_t n_active = 44;           ///< §5.2
  std::size_t n_clones = 220;          ///< §5.2
  double crossover_probability = 1.0;  ///< Table 5.1: one-point recombination always
  HypermutationMode hypermutation = HypermutationMode::gp_hm;
  GpHmSettings gp_hm;                                     ///< GP-HM mode
  PolynomialMutationSettings static_mutation{0.0, 20.0};  ///< static mode: rate 1/n, η 20
  LocalSearchSettings local_search;                       ///< Table 5.1 text: 0.02, 10, 5, 0.001
  /// The thesis forms B = C' ∪ D (step 8); the learned clones are evaluated points as well,
  /// and with this set they join B too (assumption: learning's results are not thrown away).
  bool keep_learned_clones = true;
  void validate() const;
  static MliaSettings original();  ///< static hypermutation, no interpolation step
  std::string algorithm_name() const;
};

MooResult mlia(BatchEvaluator& evaluator, const MliaSettings& settings, const RunControl& control);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_MLIA_HPP
