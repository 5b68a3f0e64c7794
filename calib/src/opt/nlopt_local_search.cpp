#include "amtcal/calib/opt/nlopt_local_search.hpp"

#include <algorithm>
#include <exception>
#include <nlopt.hpp>

#include "amtcal/calib/opt/chebyshev.hpp"

namespace amtcal::calib::opt {

namespace {
struct SearchState {
  RunContext* ctx;
  const Vector* lambda;
  const Vector* z_star;
  Vector lo, width;
  Vector start_u;
  double start_g;
  Individual best;
  double best_g;
  std::uint64_t evaluations = 0;
  std::uint64_t limit = 0;  // evaluations allowed for this clone
};

double objective(const std::vector<double>& u, std::vector<double>& /*grad*/, void* data) {
  SearchState& st = *static_cast<SearchState*>(data);
  if (u == st.start_u) return st.start_g;
  if (st.evaluations >= st.limit) throw nlopt::forced_stop();  // NLopt's maxeval also counts repeats
  Vector x(u.size());
  for (std::size_t j = 0; j < u.size(); ++j) x[j] = st.lo[j] + std::clamp(u[j], 0.0, 1.0) * st.width[j];
  const std::vector<Individual> r = st.ctx->evaluate({x});
  if (r.empty()) throw nlopt::forced_stop();  // evaluation budget exhausted
  ++st.evaluations;
  const double g = chebyshev(r[0].f, *st.lambda, *st.z_star);
  if (g < st.best_g) {
    st.best_g = g;
    st.best = r[0];
  }
  return g;
}
}  // namespace

NloptSearchOutcome nlopt_local_search(RunContext& ctx, const Individual& clone, const Vector& lambda,
                                      const Vector& z_star, double initial_step, const LocalSearchSettings& settings) {
  const std::size_t n = ctx.dimension();
  SearchState st{&ctx, &lambda, &z_star, ctx.bounds().lower, Vector(n), Vector(n), 0.0, clone, 0.0};
  for (std::size_t j = 0; j < n; ++j) {
    st.width[j] = ctx.bounds().upper[j] - ctx.bounds().lower[j];
    st.start_u[j] = st.width[j] > 0.0 ? (clone.x[j] - st.lo[j]) / st.width[j] : 0.0;
  }
  st.start_g = chebyshev(clone.f, lambda, z_star);
  st.best_g = st.start_g;
  st.limit = settings.nlopt_max_evaluations;

  const nlopt::algorithm algorithm =
      settings.method == LocalSearchMethod::nlopt_praxis ? nlopt::LN_PRAXIS : nlopt::LN_BOBYQA;
  nlopt::srand(ctx.rng().split());
  try {
    nlopt::opt opt(algorithm, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(objective, &st);
    opt.set_maxeval(static_cast<int>(settings.nlopt_max_evaluations) + 1);  // +1: the known start point
    opt.set_xtol_abs(settings.min_step);
    opt.set_initial_step(std::min(initial_step, 0.5));
    std::vector<double> u = st.start_u;
    double g = 0.0;
    opt.optimize(u, g);
  } catch (const std::exception&) {
    // forced stop (budget), round-off or invalid-argument ends of NLopt: keep the best found
  }
  return {st.best, st.best_g < st.start_g, st.evaluations};
}

}  // namespace amtcal::calib::opt
