// The NLopt variant of MLIA's Lamarckian learning: LN_BOBYQA or LN_PRAXIS minimizes the
// clone's Chebyshev scalarization (eq. 5.9) in the normalized box, started at the clone with
// initial step h, every evaluation through the run context (counted and budgeted).
#ifndef AMTCAL_CALIB_OPT_NLOPT_LOCAL_SEARCH_HPP
#define AMTCAL_CALIB_OPT_NLOPT_LOCAL_SEARCH_HPP

#include "amtcal/calib/opt/lamarckian_learning.hpp"

namespace amtcal::calib::opt {

struct NloptSearchOutcome {
  Individual best;
  bool improved = false;
  std::uint64_t evaluations = 0;
};

/// settings.method must be nlopt_bobyqa or nlopt_praxis. The start point is not evaluated
/// again (its value is known). PRAXIS draws random numbers from NLopt's generator, which is
/// reseeded from ctx.rng() before every search so runs repeat for a seed.
NloptSearchOutcome nlopt_local_search(RunContext& ctx, const Individual& clone, const Vector& lambda,
                                      const Vector& z_star, double initial_step, const LocalSearchSettings& settings);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_NLOPT_LOCAL_SEARCH_HPP
