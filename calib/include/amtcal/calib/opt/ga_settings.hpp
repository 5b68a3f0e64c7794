// Settings of the binary GA (thesis §3.3.1), defaults from Table 3.2 (the SMC stages).
#ifndef AMTCAL_CALIB_OPT_GA_SETTINGS_HPP
#define AMTCAL_CALIB_OPT_GA_SETTINGS_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace amtcal::calib::opt {

struct GaSettings {
  /// n, individuals per generation (Table 3.2: 60 for the SMC stages, 200 for the fuzzy rules).
  std::size_t population_size = 60;
  /// Generations after the initial population (Table 3.2: 30; SMPC 22). Termination on the
  /// generation limit is the thesis's choice (§3.3.1 step 6).
  std::size_t max_generations = 30;
  /// Probability that a parent pair is recombined by one-point crossover (Table 3.2: 0.95).
  double crossover_probability = 0.95;
  /// Probability that an offspring is mutated at all (Table 3.2: 0.5) — per offspring, not
  /// per bit (a per-bit 0.5 would be random search).
  double mutation_probability = 0.5;
  /// Distinct bits inverted in a mutated offspring ("randomly selected n-point bits", §3.3.1;
  /// the thesis gives no n). Default 2: the smallest "n-point" flip, about 1/L per bit for
  /// the 49-bit SMC chromosomes (0.5 x 2 / 49).
  std::size_t bits_per_mutation = 2;
  /// Offspring per generation as a fraction of the population (§3.3.1 step 5: 50 %); the count
  /// is round(fraction x n), at least 1.
  double offspring_fraction = 0.5;
  /// SP of eq. 3.22 in [1, 2]: expected sampling rate of the best individual. The thesis
  /// gives no SP for its runs; 1.1 is its worked example (Table 3.1).
  double selective_pressure = 1.1;
  /// Truncation survival keeps each chromosome at most once (while there are enough distinct
  /// ones). Not in the thesis; off reproduces it exactly.
  bool distinct_survivors = false;
  /// An offspring whose decoded parameters were already evaluated in this run takes that
  /// result instead of being simulated again. For an evaluation that is a deterministic
  /// function of x this changes only the evaluation count, never the run; off evaluates
  /// every offspring as the thesis did.
  bool reuse_evaluations = true;
  /// Seed of the one random generator of the run.
  std::uint64_t seed = 1;
};

/// Allowed ranges (one place, used by validate() and docs/GA.md).
constexpr std::size_t kGaMinPopulation = 2;  // eq. 3.22 divides by n - 1
constexpr std::size_t kGaMaxPopulation = 100000;
constexpr std::size_t kGaMinGenerations = 1;
constexpr std::size_t kGaMaxGenerations = 100000;

/// A rejected setting: field is the setting's name as in the job config, reason says what is
/// wrong with the allowed range, e.g. "1 is out of range (allowed 2 .. 100000)".
struct SettingError {
  std::string field;
  std::string reason;
  std::string message() const { return field + ": " + reason; }
};

/// Every setting checked; chromosome_bits > 0 also checks bits_per_mutation against the
/// chromosome. NaN and inf are out of every range. Empty when the settings are valid.
std::vector<SettingError> validate(const GaSettings& s, std::size_t chromosome_bits = 0);

/// round(offspring_fraction x population_size), at least 1.
std::size_t offspring_count(const GaSettings& s);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_GA_SETTINGS_HPP
