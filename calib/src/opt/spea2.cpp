#include "amtcal/calib/opt/spea2.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "amtcal/calib/opt/pareto_archive.hpp"
#include "amtcal/calib/opt/sbx_offspring.hpp"
#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void Spea2Settings::validate() const {
  require_setting(population >= 2 && population % 2 == 0, "SPEA2", "population", "even and >= 2");
  require_setting(archive >= 2, "SPEA2", "archive", ">= 2");
  crossover.validate("SPEA2");
  mutation.validate("SPEA2");
}

Spea2Settings Spea2Settings::paper() {
  Spea2Settings s;
  s.population = 100;
  s.archive = 100;
  s.mutation.rate = 0.0;
  return s;
}

namespace {

double distance(const Vector& a, const Vector& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

std::vector<std::vector<double>> distance_matrix(const std::vector<Vector>& f) {
  std::vector<std::vector<double>> d(f.size(), std::vector<double>(f.size(), 0.0));
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (std::size_t j = i + 1; j < f.size(); ++j) d[i][j] = d[j][i] = distance(f[i], f[j]);
  }
  return d;
}

}  // namespace

Vector spea2_fitness(const std::vector<Vector>& f) {
  const std::size_t n = f.size();
  std::vector<double> strength(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (dominates(f[i], f[j])) strength[i] += 1.0;
    }
  }
  const std::vector<std::vector<double>> d = distance_matrix(f);
  const std::size_t k = static_cast<std::size_t>(std::floor(std::sqrt(static_cast<double>(n))));
  Vector fitness(n, 0.0);
  std::vector<double> row;
  for (std::size_t i = 0; i < n; ++i) {
    double raw = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (dominates(f[j], f[i])) raw += strength[j];
    }
    row.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) row.push_back(d[i][j]);
    }
    double sigma = 0.0;
    if (!row.empty()) {
      const std::size_t kk = std::min(std::max<std::size_t>(k, 1), row.size()) - 1;  // k-th nearest, 1-based
      std::nth_element(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(kk), row.end());
      sigma = row[kk];
    }
    fitness[i] = raw + 1.0 / (sigma + 2.0);
  }
  return fitness;
}

std::vector<std::size_t> spea2_truncate(const std::vector<Vector>& f, std::size_t keep) {
  const std::size_t n = f.size();
  std::vector<std::size_t> alive(n);
  std::iota(alive.begin(), alive.end(), std::size_t{0});
  if (n <= keep) return alive;
  const std::vector<std::vector<double>> d = distance_matrix(f);
  // Each member's distances to the other members, ascending, paired with the other's index
  // so a removed member's entry can be dropped.
  std::vector<std::vector<std::pair<double, std::size_t>>> sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) sorted[i].push_back({d[i][j], j});
    }
    std::sort(sorted[i].begin(), sorted[i].end());
  }
  std::vector<bool> removed(n, false);
  for (std::size_t count = n; count > keep; --count) {
    std::size_t victim = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (removed[i]) continue;
      if (victim == n) {
        victim = i;
        continue;
      }
      const auto& a = sorted[i];
      const auto& b = sorted[victim];
      for (std::size_t m = 0; m < a.size(); ++m) {
        if (a[m].first < b[m].first) {
          victim = i;
          break;
        }
        if (a[m].first > b[m].first) break;
      }
    }
    removed[victim] = true;
    for (std::size_t i = 0; i < n; ++i) {
      if (removed[i]) continue;
      auto& s = sorted[i];
      s.erase(std::find_if(s.begin(), s.end(), [&](const auto& e) { return e.second == victim; }));
    }
  }
  alive.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!removed[i]) alive.push_back(i);
  }
  return alive;
}

namespace {

// Environmental selection (Zitzler 2001, step 3): all with F < 1 (the non-dominated); fill
// with the best dominated by F, or truncate.
std::vector<Individual> environmental_selection(const std::vector<Individual>& all, std::size_t archive,
                                                Vector& archive_fitness) {
  const Vector fit = spea2_fitness(objectives_of(all));
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fit[a] < fit[b]; });
  std::vector<std::size_t> chosen;
  for (std::size_t i : order) {
    if (fit[i] < 1.0) chosen.push_back(i);
  }
  if (chosen.size() < archive) {
    for (std::size_t i : order) {
      if (fit[i] >= 1.0 && chosen.size() < archive) chosen.push_back(i);
    }
  } else if (chosen.size() > archive) {
    std::sort(chosen.begin(), chosen.end());
    std::vector<Vector> f;
    for (std::size_t i : chosen) f.push_back(all[i].f);
    std::vector<std::size_t> kept;
    for (std::size_t m : spea2_truncate(f, archive)) kept.push_back(chosen[m]);
    chosen = kept;
  }
  std::vector<Individual> next;
  archive_fitness.clear();
  for (std::size_t i : chosen) {
    next.push_back(all[i]);
    archive_fitness.push_back(fit[i]);
  }
  return next;
}

std::size_t tournament(const Vector& fitness, Random& rng) {
  const std::size_t a = static_cast<std::size_t>(rng.below(fitness.size()));
  const std::size_t b = static_cast<std::size_t>(rng.below(fitness.size()));
  return fitness[b] < fitness[a] ? b : a;
}

}  // namespace

MooResult spea2(BatchEvaluator& evaluator, const Spea2Settings& settings, const RunControl& control) {
  settings.validate();
  RunContext ctx(evaluator, control, "SPEA2");
  std::vector<Individual> population = ctx.evaluate(ctx.random_points(settings.population));
  Vector fitness;
  std::vector<Individual> archive = environmental_selection(population, settings.archive, fitness);
  while (!ctx.end_generation(pareto_filter(archive))) {
    population = ctx.evaluate(sbx_offspring(
        archive, settings.population, [&] { return tournament(fitness, ctx.rng()); }, settings.crossover,
        settings.mutation, ctx.bounds(), [&](Vector x) { return ctx.prepare(std::move(x)); }, ctx.rng()));
    std::vector<Individual> all = archive;
    all.insert(all.end(), population.begin(), population.end());
    archive = environmental_selection(all, settings.archive, fitness);
  }
  return ctx.finish(pareto_filter(archive));
}

}  // namespace amtcal::calib::opt
