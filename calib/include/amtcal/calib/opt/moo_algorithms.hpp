// The five compared algorithms (thesis §5.2) and the NLopt variants of MLIA by name, with
// one population size, for comparisons at equal settings.
#ifndef AMTCAL_CALIB_OPT_MOO_ALGORITHMS_HPP
#define AMTCAL_CALIB_OPT_MOO_ALGORITHMS_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "amtcal/calib/opt/moo_run.hpp"

namespace amtcal::calib::opt {

enum class MooAlgorithm { nsga2, spea2, nnia, mlia_original, mlia_gp_hm, mlia_nlopt_bobyqa, mlia_nlopt_praxis };

/// How the per-variable mutation rate of NSGA-II and SPEA2 is set: Table 5.1's 0.1 (meant for
/// the 3-variable shift problem), or the literature's 1/n (Deb 2002) for benchmark problems.
enum class MutationPreset { table_5_1, one_over_n };

/// "nsga2", "spea2", "nnia", "mlia-original", "mlia-gp-hm", "mlia-bobyqa", "mlia-praxis".
std::string algorithm_key(MooAlgorithm a);
/// The inverse of algorithm_key; std::invalid_argument naming the allowed keys otherwise.
MooAlgorithm parse_algorithm(const std::string& key);
/// Every algorithm's key (the values a job file's `algorithm` may take).
std::vector<std::string> algorithm_keys();
/// "table-5.1", "one-over-n" (a job file's `mutation`) and the preset of such a key.
std::vector<std::string> mutation_preset_keys();
MutationPreset parse_mutation_preset(const std::string& key);
/// The five of Table 5.1 in the thesis's order.
std::vector<MooAlgorithm> table_5_1_algorithms();

/// The run settings a job file (campaign, optimize, compare) may ask for, one range each.
/// Which population an algorithm can run with is moo_settings_error's answer.
inline constexpr std::size_t kMinMooPopulation = 2;
inline constexpr std::size_t kMaxMooPopulation = 100000;
inline constexpr std::size_t kMaxMooGenerations = 100000;       ///< 0 = no generation limit
inline constexpr std::uint64_t kMaxMooEvaluations = 100000000;  ///< 0 = no evaluation budget
inline constexpr std::size_t kMaxCoverageSuccessive = 1000;     ///< 0 = coverage rule off
inline constexpr double kMaxDecisionStep_ms = 50.0;             ///< 0 = continuous

/// Why run_moo(a, ..., population, preset, ...) would reject its settings: the algorithm's own
/// check of the settings run_moo builds (e.g. NSGA-II's even population, MLIA's nA =
/// population / 5 >= 1), as one line; empty if it runs. For config readers, before anything runs.
std::string moo_settings_error(MooAlgorithm a, std::size_t population, MutationPreset preset);

/// Runs `a` with population (= nD = nC, archive) `population` and nA = population / 5 (Table
/// 5.1: 220 and 44), every other setting at its default (Table 5.1, §5.2 text).
MooResult run_moo(MooAlgorithm a, BatchEvaluator& evaluator, std::size_t population, MutationPreset preset,
                  const RunControl& control);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_MOO_ALGORITHMS_HPP
