// `amtcal-calib optimize`: the shift-trajectory optimization of thesis §5.2-5.3. MLIA (GP-HM)
// (or any algorithm of moo_algorithms) searches p = (t1, t2, t3) in [75, 250] ms for the
// (D, tsyn) Pareto front of the SiL synchronizer shift at a configured operating point and
// controller; the final Pareto set is re-simulated for every criterion (jpos, apos, jneg, Wear)
// and the comfort / middle / sport picks are taken from it (front_picks.hpp).
//
// Checkpoint and resume: after every generation the evaluations so far (exact x -> result)
// go to DIR/checkpoint.json. A resumed run starts the algorithm again with the same seed and
// answers the checkpointed evaluations from that record, so it follows exactly the path of an
// uninterrupted run and only the remaining evaluations are simulated (moo_evaluation_cache.hpp).
// Config schema and output files: docs/MOO.md, "optimize job".
#ifndef AMTCAL_CALIB_JOBS_OPTIMIZE_JOB_HPP
#define AMTCAL_CALIB_JOBS_OPTIMIZE_JOB_HPP

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/jobs/shift_job_config.hpp"
#include "amtcal/calib/opt/front_picks.hpp"
#include "amtcal/calib/opt/moo_run.hpp"

namespace amtcal::calib::jobs {

struct OptimizeSettings {
  std::string algorithm = "mlia-gp-hm";  ///< a key of opt::parse_algorithm
  std::uint64_t seed = 1;
  std::size_t population = 220;         ///< Table 5.1: nD = nC = 220 (archive for SPEA2), nA = population / 5
  std::string mutation = "table-5.1";   ///< NSGA-II/SPEA2 rate: "table-5.1" (0.1) or "one-over-n"
  std::size_t generations = 22;         ///< Table 5.1; 0 = no generation limit
  std::uint64_t evaluations = 0;        ///< evaluation budget; 0 = none
  std::size_t coverage_successive = 0;  ///< coverage rule (§5.1.6; thesis 2); 0 = off
  double coverage_threshold = 0.96;
  double decision_step_ms = 1.0;  ///< grid of t1, t2, t3 (thesis: whole ms); 0 = continuous
  unsigned threads = 0;           ///< 0 = all hardware threads; does not change the result
  ShiftJobConfig shift;
  /// Everything that determines the result (all but threads), exactly; a checkpoint is only
  /// resumed with the same fingerprint.
  std::string fingerprint() const;
  opt::RunControl run_control() const;
};

/// Reads [optimize], [operating_point], [controller]; InputError (file:line:column: field:
/// reason) on bad input, before anything runs.
OptimizeSettings read_optimize_settings(ConfigFile& config);

/// One point of the final Pareto set, re-simulated with every criterion.
struct ShiftPoint {
  double t1_ms = 0.0, t2_ms = 0.0, t3_ms = 0.0;
  double D_m_s3 = 0.0, tsyn_ms = 0.0;  ///< the objectives
  double jpos_m_s3 = 0.0, apos_m_s2 = 0.0, jneg_m_s3 = 0.0, wear_J = 0.0;
};

struct OptimizeStats {
  std::uint64_t evaluations = 0;               ///< the algorithm's, local search included
  std::uint64_t local_search_evaluations = 0;  ///< part of evaluations
  std::uint64_t simulations = 0;               ///< SiL shifts run by this invocation
  /// Evaluations answered without a simulation: a repeated x (the grid makes repeats common)
  /// or, on resume, one recorded in the checkpoint. evaluations = simulations + cache_hits.
  std::uint64_t cache_hits = 0;
  std::uint64_t checkpoint_entries = 0;  ///< distinct evaluations loaded from the checkpoint on resume
  /// Distinct points evaluated by the whole run (checkpoint included). Two threads may
  /// simulate a repeated point of one batch at once, so simulations can exceed the distinct
  /// count of this invocation by a few; this figure is the same for any thread count.
  std::uint64_t distinct_points = 0;
  std::uint64_t final_simulations = 0;  ///< re-simulation of the final set for all criteria
  std::size_t generations = 0;
  std::size_t failures = 0;  ///< evaluations scored as failed shifts
  std::string stop_reason;
  double wall_s = 0.0;                ///< this invocation
  double wall_s_before_resume = 0.0;  ///< the checkpoint's invocations (0 without resume)
  bool resumed = false;
  std::size_t resumed_after_generation = 0;
  unsigned threads = 0;
};

/// A point whose shift failed (scored with the worst objectives), and why.
struct FailedShift {
  opt::Vector x;
  std::string cause;
};

struct OptimizeOutcome {
  opt::MooResult result;            ///< history = every generation's front
  std::vector<FailedShift> failed;  ///< every distinct failed point of the run, ordered by x
  std::vector<ShiftPoint> pareto;   ///< the final set, ascending tsyn (sport first)
  opt::FrontPicks picks;            ///< indices into pareto
  OptimizeStats stats;
  bool interrupted = false;  ///< stopped by hooks.keep_going; only the checkpoint was written
};

struct OptimizeHooks {
  std::function<void(const std::string&)> progress;  ///< one line per generation and phase
  /// Called after generation g's checkpoint is written; false stops the run there.
  std::function<bool(std::size_t generation)> keep_going;
};

/// Runs the job, checkpointing into out_dir (created). resume: continue from
/// out_dir/checkpoint.json (InputError naming the file and key if it is missing, unreadable,
/// from another config or damaged: a generation beyond the configured limit, an x outside the
/// decision box or grid, objectives that are not two finite values, ...).
OptimizeOutcome run_optimize(const OptimizeSettings& s, const std::filesystem::path& out_dir, bool resume,
                             const OptimizeHooks& hooks);

/// pareto.csv, picks.csv, generations.csv, failures.csv, run.json, summary.txt and config.toml
/// (the job file as given) as one OutputSet (calib/formats/atomic_file.hpp): replaced together,
/// checkpoint.json and other files of out_dir carried over.
void write_optimize_outputs(const std::filesystem::path& out_dir, const OptimizeOutcome& o, const OptimizeSettings& s,
                            const std::string& config_text);

std::string format_pareto_csv(const OptimizeOutcome& o);
std::string format_picks_csv(const OptimizeOutcome& o);
std::string format_generations_csv(const opt::MooResult& r);
std::string format_failures_csv(const OptimizeOutcome& o);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_OPTIMIZE_JOB_HPP
