// `amtcal-calib tune`: the GA controller tuning of thesis §3.3.2 as a job. The stages run in
// sequence, each from the previous stage's result (docs/TUNING.md):
//   1. SMSC and the SMC part of FSMPC (c1, c2, lambda, W of each), SMPC and fuzzy tuner off;
//   2. SMPC (c1, c2, lambda, W) on deliberately perturbed trajectories (t1, t2, t3), fuzzy off;
//   3. the 294-bit fuzzy rule base, everything on.
// A stage's `smpc` / `fuzzy` switches hold only while it is scored; the carried calibration keeps
// the start calibration's flags. Outputs (written into a temporary directory beside DIR, which
// then replaces DIR in one rename; a failed or interrupted job leaves DIR as it was):
//   calibration.csv  the tuned tcu::ActuatorCalibration (calib/formats/actuator_calibration_csv)
//   history.csv      per stage and generation: max and mean fitness (Fig. 3.22), best e_NRMS
//   tracking.csv     PI / hand-tuned (start) ASMC / GA-tuned ASMC: e_max, e_RMS, e_NRMS (Table 3.7)
//   summary.txt      stage wall times, evaluations, evaluations/s, the comparison table
//   config.toml      the config used (with the seed)
#ifndef AMTCAL_CALIB_JOBS_TUNE_JOB_HPP
#define AMTCAL_CALIB_JOBS_TUNE_JOB_HPP

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/jobs/stop_request.hpp"
#include "amtcal/calib/opt/ga.hpp"
#include "amtcal/calib/opt/ga_settings.hpp"
#include "amtcal/calib/problems/controller_tuning.hpp"
#include "amtcal/calib/sil/tracking_comparison.hpp"

namespace amtcal::calib::jobs {

struct TuneStageSettings {
  std::string name;
  bool fuzzy_rules = false;                     ///< kind = "fuzzy-rules"
  std::vector<opt::TunedParameter> parameters;  ///< kind = "parameters"
  bool pi = false;                              ///< controller = "pi": tunes the PI baseline (sync_pi.*)
  bool smpc = true, fuzzy = true;               ///< ASMC parts active while scoring
  std::vector<opt::TuningCase> cases;
  opt::GaSettings ga;
};

struct TuneSettings {
  SyncBenchSetup bench;
  /// [[tune.check]]: further gear pairs every evaluation runs the stage's first case in, for the
  /// lock-once and completion penalties (controller_tuning.hpp); the rest of the setup as bench.
  std::vector<SyncBenchSetup> engagement_checks;
  std::string start = "hand-tuned";  ///< "hand-tuned", "default" (the compiled one) or a calibration file
  tcu::ActuatorCalibration start_calibration{};
  bool noise = false;
  std::uint64_t noise_seed = 1;
  int tail_ms = 60;
  double effort_weight_pct_per_A_s = 0.0;  ///< valve-effort term of the objective (problems/controller_tuning.hpp)
  unsigned threads = 0;                    ///< 0 = all hardware threads
  std::uint64_t seed = 1;                  ///< stage k's GA seed is seed + k - 1 unless the stage sets its own
  std::vector<TuneStageSettings> stages;
  bool compare = true;  ///< the Table 3.7 comparison on the default case + adaptability sweeps
};

/// Reads the [tune] table; InputError (file:line:column: field: reason) on bad input.
TuneSettings read_tune_settings(ConfigFile& config);

struct TuneProgress {
  std::size_t stage = 0, stage_count = 0;
  std::string stage_name;
  opt::GaProgress ga;
  std::uint64_t offspring_per_generation = 0;
};

/// A failed evaluation of a tuning stage.
struct TuneFailure {
  std::uint64_t evaluation_index = 0;  ///< in the stage's evaluation sequence (0-based)
  std::string cause;                   ///< the case (t1/t2/t3) and why it failed
  tcu::ActuatorCalibration calibration{};
};
/// Failed evaluations saved per stage (failures.csv lists them, failures/ holds their files).
inline constexpr std::size_t kMaxSavedFailures = 20;

struct TuneStageResult {
  std::string name;
  std::vector<opt::GenerationStats> history;
  double best_objective = 0.0;
  /// Objective, e_NRMS and valve effort on the stage's cases: the stage's start calibration and its best.
  opt::TrackingScore start_score, best_score;
  std::uint64_t evaluations = 0, reused_evaluations = 0;
  std::size_t failed_evaluations = 0;
  std::vector<std::string> failure_samples;  ///< first few failure causes
  /// The calibrations of the first kMaxSavedFailures failed evaluations, as evaluated (with the
  /// stage's switches), so a failure can be replayed: `amtcal-sil --calibration FILE --t1 ..`.
  std::vector<TuneFailure> failures;
  double wall_s = 0.0;
  std::size_t chromosome_bits = 0;
};

struct TuneOutcome {
  tcu::ActuatorCalibration tuned{};
  std::vector<TuneStageResult> stages;
  std::vector<TrackingRow> comparison;  ///< PI, hand-tuned ASMC, GA-tuned ASMC
  std::string summary;
};

/// Runs every stage. progress is called after every generation; then stop is polled, and a
/// request throws Interrupted (nothing is written).
TuneOutcome run_tune(const TuneSettings& s, const std::function<void(const TuneProgress&)>& progress,
                     const StopPoll& stop = {});

/// history.csv and tracking.csv text.
std::string format_tune_history_csv(const std::vector<TuneStageResult>& stages);
std::string format_tracking_csv(const std::vector<TrackingRow>& rows);

/// Writes every output as one OutputSet (calib/formats/atomic_file.hpp): staged beside out_dir,
/// swapped in together; on any failure out_dir is untouched. stop is polled before the swap: a request removes the
/// temporary directory and throws Interrupted, out_dir untouched.
void write_tune_outputs(const std::filesystem::path& out_dir, const TuneOutcome& outcome,
                        const std::string& config_text, const std::string& config_name, const StopPoll& stop = {});

/// The three-column labels of the comparison rows.
const char* comparison_label(std::size_t row_kind);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_TUNE_JOB_HPP
