#include "amtcal/calib/opt/ga_operators.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>

#include "number_text.hpp"

namespace amtcal::calib::opt {

namespace {

/// Indices by descending fitness; stable, so equal fitness keeps index order.
std::vector<std::size_t> descending_order(const std::vector<double>& fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
  return order;
}

}  // namespace

double fitness_from_objective(double e) {
  if (!std::isfinite(e) || e < 0.0) {
    throw std::domain_error("objective " + format_double_exact(e) +
                            " cannot be mapped to a fitness: F = 1/(1 + e) (eq. 3.21) needs a finite e >= 0");
  }
  return 1.0 / (1.0 + e);  // eq. 3.21
}

double scaled_rank(std::size_t pos, std::size_t n, double selective_pressure) {
  if (n < 2 || pos < 1 || pos > n) {
    throw std::invalid_argument("scaled_rank: position " + std::to_string(pos) + " of " + std::to_string(n) +
                                " (needs 1 <= pos <= n, n >= 2)");
  }
  const double sp = selective_pressure;
  // eq. 3.22
  return 2.0 - sp + 2.0 * (sp - 1.0) * static_cast<double>(pos - 1) / static_cast<double>(n - 1);
}

std::size_t RouletteWheel::pick(double r) const {
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), r);
  const std::size_t k =
      (it == cumulative.end()) ? cumulative.size() - 1 : static_cast<std::size_t>(it - cumulative.begin());
  return order.at(k);
}

RouletteWheel make_rank_roulette(const std::vector<double>& fitness, double selective_pressure) {
  const std::size_t n = fitness.size();
  RouletteWheel w;
  w.order = descending_order(fitness);
  w.probability.resize(n);
  w.cumulative.resize(n);
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // order[0] is the fittest, Pos = n.
    w.probability[k] = scaled_rank(n - k, n, selective_pressure) / static_cast<double>(n);
    sum += w.probability[k];
    w.cumulative[k] = sum;
  }
  if (n > 0) w.cumulative.back() = 1.0;  // the ranks sum to n exactly; remove rounding noise
  return w;
}

void one_point_crossover(const Chromosome& a, const Chromosome& b, std::size_t cut, Chromosome& child1,
                         Chromosome& child2) {
  if (a.size() != b.size()) throw std::invalid_argument("one_point_crossover: parents of unequal length");
  if (cut < 1 || cut >= a.size()) {
    throw std::invalid_argument("one_point_crossover: cut " + std::to_string(cut) + " outside 1 .. " +
                                std::to_string(a.size() > 0 ? a.size() - 1 : 0));
  }
  const auto at_cut = static_cast<std::ptrdiff_t>(cut);
  child1.assign(a.begin(), a.begin() + at_cut);
  child1.insert(child1.end(), b.begin() + at_cut, b.end());
  child2.assign(b.begin(), b.begin() + at_cut);
  child2.insert(child2.end(), a.begin() + at_cut, a.end());
}

void mutate_bits(Chromosome& c, std::size_t bits, Random& rng) {
  if (bits > c.size()) {
    throw std::invalid_argument("mutate_bits: " + std::to_string(bits) + " bits requested, the chromosome has " +
                                std::to_string(c.size()));
  }
  std::vector<std::size_t> loci(c.size());
  std::iota(loci.begin(), loci.end(), std::size_t{0});
  for (std::size_t k = 0; k < bits; ++k) {
    const std::size_t j = k + static_cast<std::size_t>(rng.below(c.size() - k));
    std::swap(loci[k], loci[j]);
    c[loci[k]] = static_cast<std::uint8_t>(c[loci[k]] ^ 1U);
  }
}

std::vector<Chromosome> make_offspring(const std::vector<Chromosome>& parents, const std::vector<double>& fitness,
                                       const GaSettings& settings, std::size_t count, Random& rng) {
  if (parents.empty() || parents.size() != fitness.size()) {
    throw std::invalid_argument("make_offspring: " + std::to_string(parents.size()) + " parents, " +
                                std::to_string(fitness.size()) + " fitness values");
  }
  const RouletteWheel wheel = make_rank_roulette(fitness, settings.selective_pressure);
  const std::size_t length = parents.front().size();
  std::vector<Chromosome> children;
  children.reserve(count + 1);
  Chromosome c1, c2;
  while (children.size() < count) {
    const Chromosome& a = parents[wheel.pick(rng.uniform())];
    const Chromosome& b = parents[wheel.pick(rng.uniform())];
    if (length >= 2 && rng.bernoulli(settings.crossover_probability)) {
      const std::size_t cut = 1 + static_cast<std::size_t>(rng.below(length - 1));
      one_point_crossover(a, b, cut, c1, c2);
    } else {
      c1 = a;
      c2 = b;
    }
    children.push_back(c1);
    if (children.size() < count) children.push_back(c2);
  }
  for (Chromosome& c : children) {
    if (rng.bernoulli(settings.mutation_probability)) mutate_bits(c, settings.bits_per_mutation, rng);
  }
  return children;
}

std::vector<std::size_t> truncation_survivors(const std::vector<double>& fitness, std::size_t keep) {
  std::vector<std::size_t> order = descending_order(fitness);
  if (keep < order.size()) order.resize(keep);
  return order;
}

std::vector<std::size_t> distinct_truncation_survivors(const std::vector<double>& fitness,
                                                       const std::vector<Chromosome>& chromosomes, std::size_t keep) {
  const std::vector<std::size_t> order = descending_order(fitness);
  std::vector<std::size_t> kept, duplicates;
  std::set<Chromosome> seen;
  for (std::size_t i : order) {
    if (kept.size() == keep) break;
    (seen.insert(chromosomes[i]).second ? kept : duplicates).push_back(i);
  }
  // Too few distinct chromosomes: fill up with the fittest duplicates, then restore fitness order.
  for (std::size_t k = 0; kept.size() < keep && k < duplicates.size(); ++k) kept.push_back(duplicates[k]);
  std::stable_sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) {
    return fitness[a] > fitness[b] || (fitness[a] == fitness[b] && a < b);
  });
  return kept;
}

}  // namespace amtcal::calib::opt
