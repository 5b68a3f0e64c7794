#include "amtcal/calib/opt/ga.hpp"

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>

#include "amtcal/calib/opt/ga_operators.hpp"
#include "amtcal/calib/opt/random.hpp"
#include "number_text.hpp"

namespace amtcal::calib::opt {

namespace {

void check_inputs(const Problem& problem, const GeneLayout& layout, const GaSettings& settings,
                  const std::vector<Vector>& initial) {
  const std::vector<SettingError> errors = validate(settings, layout.chromosome_bits());
  if (!errors.empty()) {
    std::string msg;
    for (const SettingError& e : errors) msg += (msg.empty() ? "" : "\n") + e.message();
    throw std::invalid_argument(msg);
  }
  if (problem.objective_count() != 1) {
    throw std::invalid_argument("GA: problem '" + problem.name() + "' has " +
                                std::to_string(problem.objective_count()) +
                                " objectives; the GA minimizes exactly one (eq. 3.21)");
  }
  if (layout.gene_count() == 0) throw std::invalid_argument("GA: the gene layout is empty");
  const Bounds b = problem.bounds();
  if (layout.gene_count() != b.lower.size() || b.upper.size() != b.lower.size()) {
    throw std::invalid_argument("GA: the gene layout has " + std::to_string(layout.gene_count()) + " genes, problem '" +
                                problem.name() + "' " + std::to_string(b.lower.size()) + " decision variables");
  }
  for (std::size_t i = 0; i < layout.gene_count(); ++i) {
    const Gene& g = layout.genes()[i];
    if (g.min < b.lower[i] || g.max > b.upper[i]) {
      throw std::invalid_argument("GA: gene " + g.name + " range [" + format_double_exact(g.min) + ", " +
                                  format_double_exact(g.max) + "] is outside the problem's bounds [" +
                                  format_double_exact(b.lower[i]) + ", " + format_double_exact(b.upper[i]) + "]");
    }
  }
  if (initial.size() > settings.population_size) {
    throw std::invalid_argument("GA: " + std::to_string(initial.size()) + " initial individuals for a population of " +
                                std::to_string(settings.population_size));
  }
}

/// What an evaluation gave, kept for reuse_evaluations.
struct Outcome {
  double objective = 0.0;
  bool ok = true;
};
/// Every decision vector evaluated in this run. Ordered by the vectors' values, so its use
/// depends on nothing but the run's own sequence of decision vectors.
using Memo = std::map<Vector, Outcome>;

GaIndividual individual(Chromosome c, Vector x, const Outcome& o) {
  GaIndividual ind;
  ind.chromosome = std::move(c);
  ind.x = std::move(x);
  ind.objective = o.objective;
  ind.fitness = fitness_from_objective(o.objective);  // eq. 3.21
  ind.ok = o.ok;
  return ind;
}

/// Decodes the chromosomes and evaluates them as one BatchEvaluator call. With a memo, a
/// decision vector evaluated before in this run (or twice in this batch) is not simulated
/// again; `reused` counts those.
std::vector<GaIndividual> evaluate(BatchEvaluator& evaluator, const GeneLayout& layout,
                                   std::vector<Chromosome> chromosomes, Memo* memo, std::uint64_t& reused) {
  constexpr std::size_t kFromMemo = static_cast<std::size_t>(-1);
  const std::size_t n = chromosomes.size();
  std::vector<Vector> xs(n);
  std::vector<Vector> pending;  // what the evaluator runs, in first-seen order
  std::vector<std::size_t> source(n, kFromMemo);
  std::map<Vector, std::size_t> pending_index;
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = layout.decode(chromosomes[i]);
    if (memo != nullptr) {
      if (memo->count(xs[i]) > 0) {
        ++reused;
        continue;
      }
      const auto it = pending_index.find(xs[i]);
      if (it != pending_index.end()) {
        source[i] = it->second;
        ++reused;
        continue;
      }
      pending_index.emplace(xs[i], pending.size());
    }
    source[i] = pending.size();
    pending.push_back(xs[i]);
  }
  const std::vector<Evaluation> r = evaluator.evaluate(pending);
  std::vector<GaIndividual> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Outcome o =
        source[i] == kFromMemo ? memo->at(xs[i]) : Outcome{r[source[i]].objectives.at(0), r[source[i]].ok};
    out.push_back(individual(std::move(chromosomes[i]), std::move(xs[i]), o));
  }
  if (memo != nullptr) {
    for (std::size_t k = 0; k < pending.size(); ++k) memo->emplace(pending[k], Outcome{r[k].objectives.at(0), r[k].ok});
  }
  return out;
}

std::vector<double> fitness_of(const std::vector<GaIndividual>& pop) {
  std::vector<double> f(pop.size());
  for (std::size_t i = 0; i < pop.size(); ++i) f[i] = pop[i].fitness;
  return f;
}

std::vector<Chromosome> chromosomes_of(const std::vector<GaIndividual>& pop) {
  std::vector<Chromosome> c(pop.size());
  for (std::size_t i = 0; i < pop.size(); ++i) c[i] = pop[i].chromosome;
  return c;
}

/// Step 5: keeps the population_size fittest of parents + offspring, fittest first.
std::vector<GaIndividual> truncate(std::vector<GaIndividual> combined, std::size_t keep, bool distinct) {
  const std::vector<std::size_t> survivors =
      distinct ? distinct_truncation_survivors(fitness_of(combined), chromosomes_of(combined), keep)
               : truncation_survivors(fitness_of(combined), keep);
  std::vector<GaIndividual> next;
  next.reserve(survivors.size());
  for (std::size_t i : survivors) next.push_back(std::move(combined[i]));
  return next;
}

GenerationStats stats_of(std::size_t generation, const std::vector<GaIndividual>& pop, std::uint64_t evaluations) {
  GenerationStats st;
  st.generation = generation;
  st.max_fitness = pop.front().fitness;  // the population is kept fittest first
  st.best_objective = pop.front().objective;
  double sum = 0.0;
  for (const GaIndividual& ind : pop) sum += ind.fitness;
  st.mean_fitness = sum / static_cast<double>(pop.size());
  st.evaluations = evaluations;
  return st;
}

}  // namespace

GaResult run_ga(BatchEvaluator& evaluator, const GeneLayout& layout, const GaSettings& settings,
                const GaProgressCallback& progress, const std::vector<Vector>& initial) {
  check_inputs(evaluator.problem(), layout, settings, initial);
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t evaluations_before = evaluator.evaluation_count();
  const std::size_t failures_before = evaluator.failures().size();
  Random rng(settings.seed);
  GaResult result;
  Memo memo;
  Memo* const reuse = settings.reuse_evaluations ? &memo : nullptr;

  auto record = [&](std::size_t generation, const std::vector<GaIndividual>& pop) {
    const std::uint64_t evaluations = evaluator.evaluation_count() - evaluations_before;
    result.history.push_back(stats_of(generation, pop, evaluations));
    if (progress) {
      const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      GaProgress p;
      p.generation = generation;
      p.max_generations = settings.max_generations;
      p.best_fitness = result.history.back().max_fitness;
      p.mean_fitness = result.history.back().mean_fitness;
      p.evaluations = evaluations;
      p.evaluations_per_second = elapsed_s > 0.0 ? static_cast<double>(evaluations) / elapsed_s : 0.0;
      progress(p);
    }
  };

  // Step 1: initialization (Fig. 3.14), given individuals first, the rest uniformly random bits.
  std::vector<Chromosome> first(settings.population_size);
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (i < initial.size()) {
      first[i] = layout.encode(initial[i]);
    } else {
      first[i].resize(layout.chromosome_bits());
      for (std::uint8_t& bit : first[i]) bit = rng.bernoulli(0.5) ? 1 : 0;
    }
  }
  // Step 2 on the initial population; sorted fittest first like every later population.
  std::vector<GaIndividual> pop =
      truncate(evaluate(evaluator, layout, std::move(first), reuse, result.reused_evaluations),
               settings.population_size, settings.distinct_survivors);
  record(0, pop);

  const std::size_t count = offspring_count(settings);
  for (std::size_t generation = 1; generation <= settings.max_generations; ++generation) {
    std::vector<GaIndividual> offspring =
        evaluate(evaluator, layout, make_offspring(chromosomes_of(pop), fitness_of(pop), settings, count, rng), reuse,
                 result.reused_evaluations);
    // Step 5: parents first, so a tie keeps the incumbent.
    for (GaIndividual& ind : offspring) pop.push_back(std::move(ind));
    pop = truncate(std::move(pop), settings.population_size, settings.distinct_survivors);
    record(generation, pop);
  }

  result.best = pop.front();
  result.population = std::move(pop);
  result.evaluations = evaluator.evaluation_count() - evaluations_before;
  result.failed_evaluations = evaluator.failures().size() - failures_before;
  return result;
}

}  // namespace amtcal::calib::opt
