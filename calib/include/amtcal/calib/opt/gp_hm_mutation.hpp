// Gaussian and polynomial hybrid mutation, GP-HM (thesis §5.1.5, eq. 5.11-5.15):
// c'_i = c_i + δ (yu − yd) (5.11), δ polynomial (5.12, η 20) or Gaussian 0.1 N(0,1) (5.13);
// an antibody mutates in Gaussian mode iff U(0,1) < asp (5.14), and each of its variables
// mutates with the generation-dependent probability pm (5.15). Results are clipped to the
// bounds (SPEC §6.2).
#ifndef AMTCAL_CALIB_OPT_GP_HM_MUTATION_HPP
#define AMTCAL_CALIB_OPT_GP_HM_MUTATION_HPP

#include <cstddef>

#include "amtcal/calib/opt/problem.hpp"
#include "amtcal/calib/opt/random.hpp"

namespace amtcal::calib::opt {

struct GpHmSettings {
  double eta = 20.0;                      ///< polynomial distribution index (eq. 5.12)
  double gaussian_scale = 0.1;            ///< δ = scale · N(0,1) (eq. 5.13)
  double xm = 0.3;                        ///< initial Gaussian probability (eq. 5.14)
  double ym = 0.2;                        ///< its decrease over the run (eq. 5.14)
  double min_mutation_probability = 0.0;  ///< minpm of eq. 5.15; 0 means 1/n
  double p = 0.2;                         ///< mutation-scale parameter of eq. 5.15
  void validate() const;                  ///< throws std::invalid_argument naming the setting
};

/// eq. 5.15: (1 + p) minpm − 2 p minpm · progress for progress ≤ 1/2, else minpm, with
/// progress = G / Gmax.
double gp_hm_mutation_probability(double progress, double min_pm, double p);

/// eq. 5.14: (xm − ym · progress) · (fit − min_fit) / (max_fit − min_fit); when all fitness
/// values are equal the fitness factor is taken as 1 (nothing is more crowded than another).
double gp_hm_switch(double progress, double fit, double min_fit, double max_fit, double xm, double ym);

/// eq. 5.12 with the thesis's max(yu − c, c − yd)/(yu − yd) in both branches; r in [0, 1).
double gp_hm_polynomial_delta(double r, double c, double yd, double yu, double eta);

enum class MutationMode { polynomial, gaussian };

/// Mutates x in place (eq. 5.11) in the mode chosen by asp; returns the mode.
MutationMode gp_hm_mutate(Vector& x, const Bounds& bounds, double asp, double pm, const GpHmSettings& settings,
                          Random& rng);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_GP_HM_MUTATION_HPP
