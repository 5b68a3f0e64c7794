#include "amtcal/calib/opt/mlia.hpp"

#include <algorithm>

#include "amtcal/calib/opt/crowding_distance.hpp"
#include "amtcal/calib/opt/immune_selection.hpp"
#include "amtcal/calib/opt/one_point_crossover.hpp"
#include "amtcal/calib/opt/proportional_cloning.hpp"
#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void MliaSettings::validate() const {
  require_setting(n_dominant >= 2, "MLIA", "n_dominant", ">= 2");
  require_setting(n_active >= 1 && n_active <= n_dominant, "MLIA", "n_active", "in [1, n_dominant]");
  require_setting(n_clones >= n_active, "MLIA", "n_clones", ">= n_active");
  require_setting(crossover_probability >= 0.0 && crossover_probability <= 1.0, "MLIA", "crossover_probability",
                  "in [0, 1]");
  static_mutation.validate("MLIA (static hypermutation)");
  gp_hm.validate();
  local_search.validate();
}

MliaSettings MliaSettings::original() {
  MliaSettings s;
  s.hypermutation = HypermutationMode::static_polynomial;
  s.local_search.method = LocalSearchMethod::hollow_middle;
  return s;
}

std::string MliaSettings::algorithm_name() const {
  std::string name = hypermutation == HypermutationMode::gp_hm ? "MLIA (GP-HM" : "MLIA (original";
  switch (local_search.method) {
    case LocalSearchMethod::nlopt_bobyqa:
      name += ", NLopt BOBYQA";
      break;
    case LocalSearchMethod::nlopt_praxis:
      name += ", NLopt PRAXIS";
      break;
    case LocalSearchMethod::none:
      name += ", no local search";
      break;
    case LocalSearchMethod::hollow_middle:
      if (hypermutation == HypermutationMode::gp_hm) name += ", no interpolation";
      break;
    case LocalSearchMethod::powell:
      if (hypermutation == HypermutationMode::static_polynomial) name += ", Powell";
      break;
  }
  return name + ")";
}

MooResult mlia(BatchEvaluator& evaluator, const MliaSettings& settings, const RunControl& control) {
  settings.validate();
  RunContext ctx(evaluator, control, settings.algorithm_name());
  std::vector<Individual> dominant =
      update_dominant(ctx.evaluate(ctx.random_points(settings.n_dominant)), settings.n_dominant);  // steps 1-2
  std::uint64_t learning_evaluations = 0;
  const double min_pm = settings.gp_hm.min_mutation_probability > 0.0 ? settings.gp_hm.min_mutation_probability
                                                                      : 1.0 / static_cast<double>(ctx.dimension());
  while (!ctx.end_generation(dominant)) {                                               // step 3
    const std::vector<Individual> active = select_active(dominant, settings.n_active);  // step 4
    std::vector<std::size_t> parent;
    std::vector<Individual> clones = proportional_clones(active, settings.n_clones, &parent);             // step 5
    learning_evaluations += lamarckian_learning(ctx, clones, active, settings.local_search).evaluations;  // step 6
    if (ctx.budget_exhausted()) {
      // The budget ended inside the learning: its improved clones are evaluated points, keep them.
      clones.insert(clones.end(), dominant.begin(), dominant.end());
      dominant = update_dominant(clones, settings.n_dominant);
      continue;
    }
    // Step 7: one-point recombination with a random active antibody, then hypermutation.
    const Vector fitness = finite_crowding_distance(objectives_of(active));
    const double fit_min = *std::min_element(fitness.begin(), fitness.end());
    const double fit_max = *std::max_element(fitness.begin(), fitness.end());
    const double progress = ctx.progress();
    const double pm = gp_hm_mutation_probability(progress, min_pm, settings.gp_hm.p);  // eq. 5.15
    std::vector<Vector> children;
    children.reserve(clones.size());
    for (std::size_t k = 0; k < clones.size(); ++k) {
      const Individual& partner = active[static_cast<std::size_t>(ctx.rng().below(active.size()))];
      Vector child = ctx.rng().bernoulli(settings.crossover_probability)
                         ? one_point_crossover(clones[k].x, partner.x, ctx.rng())
                         : clones[k].x;
      if (settings.hypermutation == HypermutationMode::gp_hm) {
        const double asp = gp_hm_switch(progress, fitness[parent[k]], fit_min, fit_max, settings.gp_hm.xm,
                                        settings.gp_hm.ym);  // eq. 5.14
        gp_hm_mutate(child, ctx.bounds(), asp, pm, settings.gp_hm, ctx.rng());
      } else {
        polynomial_mutation(child, ctx.bounds(), settings.static_mutation, ctx.rng());
      }
      children.push_back(std::move(child));
    }
    // Step 8: B = C' ∪ D (and the learned clones, see keep_learned_clones).
    std::vector<Individual> b = ctx.evaluate(children);
    if (settings.keep_learned_clones) b.insert(b.end(), clones.begin(), clones.end());
    b.insert(b.end(), dominant.begin(), dominant.end());
    dominant = update_dominant(b, settings.n_dominant);  // step 2
  }
  MooResult result = ctx.finish(dominant);
  result.local_search_evaluations = learning_evaluations;
  return result;
}

}  // namespace amtcal::calib::opt
