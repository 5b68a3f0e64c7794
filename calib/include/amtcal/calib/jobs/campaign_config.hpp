// The settings of a calibration campaign (`amtcal-calib campaign`, docs/CALIBRATION.md): which
// trajectory maps to produce (gear pair x shift kind over shift-speed breakpoints), the
// operating points that need an optimization, the optimizer, the SiL bench and the seeds.
//
// The synchronizer shift of the SiL bench (calib/sil/sync_shift) runs with the clutch open, so the
// shift kind (power / overrun) and the engine torque do not enter it: map cells that differ
// only in kind share one operating point (one optimization), and the maps have no torque axis.
// The road grade does enter it (the rolling body's deceleration) and is one value per campaign.
#ifndef AMTCAL_CALIB_JOBS_CAMPAIGN_CONFIG_HPP
#define AMTCAL_CALIB_JOBS_CAMPAIGN_CONFIG_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/tcu/shift_kind.hpp"

namespace amtcal::calib::jobs {

/// One map file the campaign writes: a gear pair and shift kind over shift speed.
struct CampaignMap {
  int from_gear = 1;
  int to_gear = 2;
  tcu::ShiftKind kind = tcu::ShiftKind::PowerUpshift;
  std::vector<double> shift_speeds_rpm;  ///< breakpoints, strictly increasing
  std::string name() const;              ///< shift_<from>_<to>_<kind>, e.g. shift_1_2_power_upshift
};

/// One optimization: the bench's from/to gear and input shaft speed at the trigger.
struct CampaignPoint {
  int from_gear = 1;
  int to_gear = 2;
  double shift_speed_rpm = 1500.0;
  std::string id() const;  ///< e.g. "1-2_1500rpm"; file name of its state and front
  bool operator==(const CampaignPoint& o) const {
    return from_gear == o.from_gear && to_gear == o.to_gear && shift_speed_rpm == o.shift_speed_rpm;
  }
};

struct CampaignOptimizer {
  std::string algorithm = "mlia-gp-hm";  ///< opt::algorithm_key()
  std::size_t population = 20;           ///< nD = nC (and NSGA-II/SPEA2 population); nA = population / 5
  std::size_t max_generations = 5;       ///< 0 = no limit
  std::uint64_t max_evaluations = 0;     ///< 0 = no budget
  std::size_t coverage_successive = 0;   ///< coverage rule (thesis: 2 over 0.96); 0 = off
  double coverage_threshold = 0.96;
  double decision_step_ms = 1.0;       ///< the thesis's whole milliseconds; 0 = continuous
  std::string mutation = "table-5.1";  ///< NSGA-II/SPEA2 mutation rate preset
};

struct CampaignSettings {
  std::string name = "campaign";
  std::uint64_t seed = 1;
  unsigned threads = 0;  ///< operating points run at once per process; 0 = hardware threads
  int retries = 1;       ///< further attempts of a failing point (each with a derived seed)
  std::vector<CampaignMap> maps;
  std::vector<CampaignPoint> points;  ///< unique, in the order the maps first need them
  CampaignOptimizer optimizer;
  SyncBenchSetup bench;  ///< from/to gear and speed are set per point
  SyncShiftRun run;      ///< controller and tail; durations come from the optimizer

  SyncBenchSetup bench_for(const CampaignPoint& p) const;
  /// The seed of the point's attempt (0 = first): a function of the campaign seed and the
  /// point's identity only, so adding points, thread counts or ranks never changes a result.
  std::uint64_t point_seed(const CampaignPoint& p, int attempt) const;
  /// Everything a point's result depends on, as text: a finished point is reused on resume
  /// only if its stored fingerprint is identical.
  std::string fingerprint(const CampaignPoint& p) const;
  /// Index into points, or points.size().
  std::size_t point_index(const CampaignPoint& p) const;
};

/// Reads [campaign], [[campaign.maps]], [optimizer], [bench], [shift]; InputError
/// (file:line:column: field: reason) on bad input, including a gear pair and kind listed twice.
CampaignSettings read_campaign_settings(ConfigFile& config);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_CAMPAIGN_CONFIG_HPP
