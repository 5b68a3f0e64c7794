// What a campaign writes (docs/CALIBRATION.md): one trajectory map CSV per gear pair and kind
// (docs/MAP_FORMAT.md; t1, t2, t3 of the comfort / middle / sport picks and their predicted
// criteria), the Pareto front of every operating point, the same maps as DCM, a summary.
#ifndef AMTCAL_CALIB_JOBS_CAMPAIGN_OUTPUTS_HPP
#define AMTCAL_CALIB_JOBS_CAMPAIGN_OUTPUTS_HPP

#include <optional>
#include <string>
#include <vector>

#include "amtcal/calib/formats/map_csv.hpp"
#include "amtcal/calib/jobs/campaign_point.hpp"

namespace amtcal::calib::jobs {

struct MapProvenance {
  std::string created;       ///< ISO 8601, the map's `created` key
  std::string tool_version;  ///< amtcal version
};

/// The map, or nullopt if one of its operating points has no successful outcome.
/// outcomes is indexed like settings.points (nullopt = not done / failed).
std::optional<TrajectoryMapFile> campaign_map(const CampaignSettings& settings, const CampaignMap& map,
                                              const std::vector<std::optional<PointOutcome>>& outcomes,
                                              const MapProvenance& provenance);

/// fronts/<point>.csv: a comment header (schema `amtcal-front 1`, point, pick rule), then
/// t1_ms,t2_ms,t3_ms,D_m_s3,tsyn_ms,pick (pick = comfort / middle / sport / empty).
std::string format_front_csv(const CampaignSettings& settings, const CampaignPoint& point, const PointOutcome& o);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_CAMPAIGN_OUTPUTS_HPP
