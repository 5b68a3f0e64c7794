// SPEA2 (Zitzler, Laumanns, Thiele 2001): strength-based raw fitness plus k-th nearest
// neighbour density, an archive of fixed size filled by non-dominated individuals and cut
// by the iterative nearest-neighbour truncation, binary tournament mating on the archive.
// Variation is SBX + polynomial mutation (as NSGA-II; the paper leaves it open).
#ifndef AMTCAL_CALIB_OPT_SPEA2_HPP
#define AMTCAL_CALIB_OPT_SPEA2_HPP

#include <cstddef>

#include "amtcal/calib/opt/moo_run.hpp"
#include "amtcal/calib/opt/polynomial_mutation.hpp"
#include "amtcal/calib/opt/sbx_crossover.hpp"

namespace amtcal::calib::opt {

struct Spea2Settings {
  std::size_t population = 220;                    ///< Table 5.1 (offspring per generation, even)
  std::size_t archive = 220;                       ///< archive size N̄ (Zitzler: = population)
  SbxSettings crossover{0.9, 20.0};                ///< Table 5.1: crossover 0.9
  PolynomialMutationSettings mutation{0.1, 20.0};  ///< Table 5.1: mutation 0.1 per variable
  void validate() const;
  /// Zitzler 2001's benchmark settings scaled as NSGA-II's: population = archive = 100, mutation 1/n.
  static Spea2Settings paper();
};

MooResult spea2(BatchEvaluator& evaluator, const Spea2Settings& settings, const RunControl& control);

/// SPEA2 fitness F = R + D of every member (exposed for tests): R(i) the summed strengths of
/// its dominators, D(i) = 1/(σ_k + 2) with σ_k the distance to the k-th nearest neighbour,
/// k = floor(sqrt(n)).
Vector spea2_fitness(const std::vector<Vector>& f);

/// Indices of the `keep` members that survive the archive truncation of the given
/// (non-dominated) set: repeatedly remove the member whose sorted distance list to the
/// others is lexicographically smallest.
std::vector<std::size_t> spea2_truncate(const std::vector<Vector>& f, std::size_t keep);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SPEA2_HPP
