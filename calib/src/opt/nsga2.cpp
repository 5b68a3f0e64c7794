#include "amtcal/calib/opt/nsga2.hpp"

#include <algorithm>
#include <numeric>

#include "amtcal/calib/opt/crowding_distance.hpp"
#include "amtcal/calib/opt/nondominated_sort.hpp"
#include "amtcal/calib/opt/pareto_archive.hpp"
#include "amtcal/calib/opt/sbx_offspring.hpp"
#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void Nsga2Settings::validate() const {
  require_setting(population >= 4 && population % 2 == 0, "NSGA-II", "population", "even and >= 4");
  crossover.validate("NSGA-II");
  mutation.validate("NSGA-II");
}

Nsga2Settings Nsga2Settings::paper() {
  Nsga2Settings s;
  s.population = 100;
  s.mutation.rate = 0.0;  // 1/n
  return s;
}

namespace {

struct Ranked {
  std::vector<std::size_t> rank;
  Vector crowding;
};

// Rank (front number) and crowding distance within the front, for tournament and survival.
Ranked rank_population(const std::vector<Individual>& pop) {
  Ranked r{std::vector<std::size_t>(pop.size()), Vector(pop.size())};
  const std::vector<std::vector<std::size_t>> fronts = nondominated_fronts(objectives_of(pop));
  for (std::size_t k = 0; k < fronts.size(); ++k) {
    std::vector<Vector> f;
    for (std::size_t i : fronts[k]) f.push_back(pop[i].f);
    const Vector d = crowding_distance(f);
    for (std::size_t m = 0; m < fronts[k].size(); ++m) {
      r.rank[fronts[k][m]] = k;
      r.crowding[fronts[k][m]] = d[m];
    }
  }
  return r;
}

std::size_t tournament(const Ranked& r, Random& rng) {
  const std::size_t a = static_cast<std::size_t>(rng.below(r.rank.size()));
  const std::size_t b = static_cast<std::size_t>(rng.below(r.rank.size()));
  if (r.rank[a] != r.rank[b]) return r.rank[a] < r.rank[b] ? a : b;
  if (r.crowding[a] != r.crowding[b]) return r.crowding[a] > r.crowding[b] ? a : b;
  return rng.bernoulli(0.5) ? a : b;
}

// Elitist survival: whole fronts while they fit, the last one by descending crowding distance.
std::vector<Individual> survive(const std::vector<Individual>& all, std::size_t n) {
  std::vector<Individual> next;
  for (const std::vector<std::size_t>& front : nondominated_fronts(objectives_of(all))) {
    if (next.size() + front.size() <= n) {
      for (std::size_t i : front) next.push_back(all[i]);
      continue;
    }
    std::vector<Vector> f;
    for (std::size_t i : front) f.push_back(all[i].f);
    for (std::size_t m : least_crowded(crowding_distance(f), n - next.size())) next.push_back(all[front[m]]);
    break;
  }
  return next;
}

}  // namespace

MooResult nsga2(BatchEvaluator& evaluator, const Nsga2Settings& settings, const RunControl& control) {
  settings.validate();
  RunContext ctx(evaluator, control, "NSGA-II");
  std::vector<Individual> pop = ctx.evaluate(ctx.random_points(settings.population));
  while (!ctx.end_generation(pareto_filter(pop))) {
    const Ranked r = rank_population(pop);
    const std::vector<Vector> children = sbx_offspring(
        pop, settings.population, [&] { return tournament(r, ctx.rng()); }, settings.crossover, settings.mutation,
        ctx.bounds(), [&](Vector x) { return ctx.prepare(std::move(x)); }, ctx.rng());
    std::vector<Individual> all = pop;
    const std::vector<Individual> evaluated = ctx.evaluate(children);
    all.insert(all.end(), evaluated.begin(), evaluated.end());
    pop = survive(all, settings.population);
  }
  return ctx.finish(pareto_filter(pop));
}

}  // namespace amtcal::calib::opt
