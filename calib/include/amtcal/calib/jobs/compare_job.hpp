// `amtcal-calib compare`: the multi-objective algorithms with equal settings and seeds on
// the benchmark problems and/or the SiL shift problem ("sil-shift", thesis §5.2, Fig.
// 5.13-5.14, Table 5.2), at an equal evaluation
// budget and/or an equal generation count, scored by hypervolume, IGD, convergence
// (eq. 5.17-5.18) and coverage (eq. 5.16). Config schema: docs/MOO.md, "compare job".
#ifndef AMTCAL_CALIB_JOBS_COMPARE_JOB_HPP
#define AMTCAL_CALIB_JOBS_COMPARE_JOB_HPP

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/jobs/shift_job_config.hpp"
#include "amtcal/calib/opt/moo_comparison.hpp"

namespace amtcal::calib::jobs {

struct CompareBudget {
  std::string kind;  ///< "evaluations", "simulations" (distinct points simulated) or "generations"
  std::uint64_t value = 0;
  std::string label() const { return kind + "=" + std::to_string(value); }
};

struct CompareSettings {
  std::vector<std::string> problems;
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
  std::size_t population = 100;
  std::string mutation = "one-over-n";  ///< NSGA-II/SPEA2 rate: "table-5.1" (0.1) or "one-over-n"
  std::vector<CompareBudget> budgets;   ///< each comparison is run at every budget
  unsigned threads = 0;                 ///< 0 = all hardware threads
  ShiftJobConfig shift;                 ///< operating point and controller of "sil-shift"
};

/// The name of the SiL shift problem in `problems`.
inline constexpr const char* kShiftProblemName = "sil-shift";
/// Its hypervolume reference point (D in m/s^3, tsyn in ms): about 1.1 x the largest D
/// (1.04 at t = (75, 75, 75) ms) and tsyn (662 ms at (250, 250, 250) ms) of the box corners
/// with the default operating point and controller.
inline const std::vector<double> kShiftReferencePoint{1.2, 700.0};

/// Reads the [compare] table; InputError (file:line:column: field: reason) on bad input.
CompareSettings read_compare_settings(ConfigFile& config);

struct CompareRecord {
  std::string budget;  ///< CompareBudget::label()
  opt::ComparisonRow row;
  std::size_t generations = 0;
  /// hypervolume / hypervolume of the analytic front; for the shift problem (no analytic
  /// front) / hypervolume of P*, the non-dominated set of all runs at that budget
  double hv_fraction = 0.0;
};

struct CompareOutcome {
  std::vector<CompareRecord> records;
  std::string summary;  ///< readable table with medians and spread
};

/// Runs everything. progress gets one line per finished run.
CompareOutcome run_compare(const CompareSettings& s, const std::function<void(const std::string&)>& progress);

/// compare.csv: algorithm, problem, seed, evaluations, hypervolume, igd, convergence, coverage,
/// wall_s, then budget, generations, hv_fraction.
std::string format_compare_csv(const std::vector<CompareRecord>& records);

/// Writes compare.csv, summary.txt and the config used into out_dir as one OutputSet
/// (calib/formats/atomic_file.hpp), only after the whole job has succeeded (a failed job leaves
/// earlier results untouched).
void write_compare_outputs(const std::filesystem::path& out_dir, const CompareOutcome& outcome,
                           const std::string& config_text);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_COMPARE_JOB_HPP
