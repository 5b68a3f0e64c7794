// `amtcal-calib campaign --config FILE --out DIR`: every operating point of the grid optimized
// (calib/jobs/campaign_point), in parallel over threads or MPI ranks, resumable, then the maps,
// fronts, DCM and summary written (calib/jobs/campaign_outputs). Layout of DIR:
//   state/<point>.json    finished points (resume: kept and skipped when the fingerprint matches)
//   maps/<map>.csv        trajectory maps (docs/MAP_FORMAT.md)
//   maps.dcm              the same maps in DCM 2.0
//   fronts/<point>.csv    Pareto front of each point with its picks
//   summary.txt, config.toml
// State files are written atomically as points finish; a state file that fails
// validate_point_state is damaged: reported in one line and its point computed again. maps/,
// maps.dcm, fronts/, summary.txt and config.toml are one OutputSet (formats/atomic_file.hpp),
// replaced together. A failing point is retried and reported, and the job's result is then a
// failure: the set (without the maps that need the point) is written only into a directory that
// holds no previous set; a previous set stays as it was.
#ifndef AMTCAL_CALIB_JOBS_CAMPAIGN_JOB_HPP
#define AMTCAL_CALIB_JOBS_CAMPAIGN_JOB_HPP

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "amtcal/calib/jobs/campaign_distribution.hpp"
#include "amtcal/calib/jobs/campaign_outputs.hpp"
#include "amtcal/calib/jobs/stop_request.hpp"

namespace amtcal::calib::jobs {

struct CampaignRunOptions {
  std::filesystem::path out_dir;
  MapProvenance provenance;
  std::string config_text;  ///< copied to DIR/config.toml
  /// Polled before each point starts. On a request no further point starts, the running ones
  /// finish and are kept in DIR/state, and run_campaign throws Interrupted before writing maps,
  /// fronts or the summary. Local distribution only (under MPI the ranks would disagree).
  StopPoll stop;
};

using PointRunner = std::function<PointOutcome(const CampaignSettings&, const CampaignPoint&)>;

struct CampaignReport {
  std::size_t points = 0;
  std::size_t resumed = 0;        ///< taken from DIR/state
  std::size_t computed = 0;       ///< optimized in this run
  std::size_t failed = 0;         ///< no successful attempt
  std::uint64_t evaluations = 0;  ///< SiL evaluations of the points computed in this run
  double wall_s = 0.0;
  std::vector<std::string> maps_written;  ///< map names
  std::vector<std::string> maps_missing;
  bool outputs_replaced = false;  ///< the output set was written (see above)
  std::string summary;            ///< the text of summary.txt
  bool complete() const { return failed == 0 && maps_missing.empty(); }
};

/// Runs the campaign. On the writer the report is complete; on other MPI ranks only `points`
/// is set. progress gets one line per finished point (writer only).
CampaignReport run_campaign(const CampaignSettings& settings, const CampaignRunOptions& options,
                            PointDistribution& distribution, const std::function<void(const std::string&)>& progress,
                            const PointRunner& runner = run_campaign_point);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_CAMPAIGN_JOB_HPP
