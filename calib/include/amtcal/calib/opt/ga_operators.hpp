// The operators of the binary GA (thesis §3.3.1 steps 2-5), each a small pure function so
// that the thesis's worked examples can be checked one by one.
#ifndef AMTCAL_CALIB_OPT_GA_OPERATORS_HPP
#define AMTCAL_CALIB_OPT_GA_OPERATORS_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/binary_coding.hpp"
#include "amtcal/calib/opt/ga_settings.hpp"
#include "amtcal/calib/opt/random.hpp"

namespace amtcal::calib::opt {

/// Step 2, eq. 3.21: the GA maximizes F = 1/(1 + e) of the one minimized objective e (the
/// thesis's e_NRMS of eq. 3.20 as a fraction). F is decreasing in e, so ranking by F is
/// ranking by e; F only makes the history read as Fig. 3.22. Throws std::domain_error for
/// e < 0 or a non-finite e (the map is defined for non-negative errors only).
double fitness_from_objective(double e);

/// eq. 3.22: Rank(Pos) = 2 - SP + 2 (SP - 1) (Pos - 1)/(n - 1), Pos = 1 for the least fit,
/// n for the fittest; the ranks sum to n, so Rank/n is the selection probability (Table 3.1).
double scaled_rank(std::size_t pos, std::size_t n, double selective_pressure);

/// Step 3, rank-based roulette wheel (Fig. 3.15-3.16): the individuals in descending order of
/// fitness, each with probability Rank(Pos)/n, and the cumulative probabilities in that order
/// (Table 3.1's last column). Equal fitness: the lower index counts as fitter (deterministic).
struct RouletteWheel {
  std::vector<std::size_t> order;   ///< individual indices, fittest first
  std::vector<double> probability;  ///< of order[k]
  std::vector<double> cumulative;   ///< sum of probability[0..k]; the last is exactly 1
  /// The individual whose slot holds r in [0, 1): the first k with r < cumulative[k].
  std::size_t pick(double r) const;
};
RouletteWheel make_rank_roulette(const std::vector<double>& fitness, double selective_pressure);

/// Step 4, one-point crossover (Fig. 3.17): child1 = a[0, cut) + b[cut, L), child2 = b[0, cut)
/// + a[cut, L). cut in [1, L - 1]; throws std::invalid_argument otherwise or for unequal lengths.
void one_point_crossover(const Chromosome& a, const Chromosome& b, std::size_t cut, Chromosome& child1,
                         Chromosome& child2);

/// Step 4, random mutation (Fig. 3.18): inverts `bits` distinct, uniformly chosen bits
/// (partial Fisher-Yates; bits <= L).
void mutate_bits(Chromosome& c, std::size_t bits, Random& rng);

/// Steps 3 and 4 together: `count` offspring of the parents (with their fitness). Each pair of
/// parents is two spins of the rank roulette (settings.selective_pressure); with probability
/// crossover_probability the pair is recombined at a uniform cut in [1, L - 1], else copied;
/// an odd count drops the last pair's second child. Then each offspring is mutated with
/// probability mutation_probability (bits_per_mutation distinct bits inverted).
std::vector<Chromosome> make_offspring(const std::vector<Chromosome>& parents, const std::vector<double>& fitness,
                                       const GaSettings& settings, std::size_t count, Random& rng);

/// Step 5, truncation selection (Fig. 3.19): the indices of the `keep` fittest, fittest first;
/// equal fitness keeps the lower index first (parents are listed before offspring, so a tie
/// keeps the incumbent).
std::vector<std::size_t> truncation_survivors(const std::vector<double>& fitness, std::size_t keep);

/// Truncation that keeps each chromosome once: the `keep` fittest distinct chromosomes,
/// fittest first; only if there are fewer than `keep` distinct ones are the fittest duplicates
/// added. (GaSettings::distinct_survivors.)
std::vector<std::size_t> distinct_truncation_survivors(const std::vector<double>& fitness,
                                                       const std::vector<Chromosome>& chromosomes, std::size_t keep);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_GA_OPERATORS_HPP
