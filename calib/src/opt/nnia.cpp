#include "amtcal/calib/opt/nnia.hpp"

#include "amtcal/calib/opt/immune_selection.hpp"
#include "amtcal/calib/opt/proportional_cloning.hpp"
#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void NniaSettings::validate() const {
  require_setting(n_dominant >= 2, "NNIA", "n_dominant", ">= 2");
  require_setting(n_active >= 1 && n_active <= n_dominant, "NNIA", "n_active", "in [1, n_dominant]");
  require_setting(n_clones >= n_active, "NNIA", "n_clones", ">= n_active");
  crossover.validate("NNIA");
  mutation.validate("NNIA");
}

NniaSettings NniaSettings::paper() {
  NniaSettings s;
  s.n_dominant = 100;
  s.n_active = 20;
  s.n_clones = 100;
  return s;
}

MooResult nnia(BatchEvaluator& evaluator, const NniaSettings& settings, const RunControl& control) {
  settings.validate();
  RunContext ctx(evaluator, control, "NNIA");
  std::vector<Individual> dominant =
      update_dominant(ctx.evaluate(ctx.random_points(settings.n_dominant)), settings.n_dominant);
  while (!ctx.end_generation(dominant)) {
    const std::vector<Individual> active = select_active(dominant, settings.n_active);
    const std::vector<Individual> clones = proportional_clones(active, settings.n_clones);
    std::vector<Vector> children;
    children.reserve(clones.size());
    for (const Individual& c : clones) {
      const Individual& partner = active[static_cast<std::size_t>(ctx.rng().below(active.size()))];
      Vector child = sbx_crossover(c.x, partner.x, ctx.bounds(), settings.crossover, ctx.rng()).first;
      polynomial_mutation(child, ctx.bounds(), settings.mutation, ctx.rng());
      children.push_back(std::move(child));
    }
    std::vector<Individual> b = ctx.evaluate(children);
    b.insert(b.end(), dominant.begin(), dominant.end());
    dominant = update_dominant(b, settings.n_dominant);
  }
  return ctx.finish(dominant);
}

}  // namespace amtcal::calib::opt
