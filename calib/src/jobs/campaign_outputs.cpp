#include "amtcal/calib/jobs/campaign_outputs.hpp"

#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/opt/front_picks.hpp"

namespace amtcal::calib::jobs {
namespace {

const char* const kModeNames[3] = {"comfort", "middle", "sport"};

std::string source_text(const CampaignSettings& s) {
  return "campaign " + s.name + " (seed " + std::to_string(s.seed) + ", " + s.optimizer.algorithm +
         ", SiL synchronizer shift)";
}

}  // namespace

std::optional<TrajectoryMapFile> campaign_map(const CampaignSettings& settings, const CampaignMap& map,
                                              const std::vector<std::optional<PointOutcome>>& outcomes,
                                              const MapProvenance& provenance) {
  TrajectoryMapFile f;
  f.name = map.name();
  f.gear_from = map.from_gear;
  f.gear_to = map.to_gear;
  f.kind = map.kind;
  f.x_shift_speed_rpm = map.shift_speeds_rpm;
  f.source = source_text(settings);
  f.created = provenance.created;
  f.tool_version = provenance.tool_version;
  f.criteria_columns = {"tsyn_ms", "D_m_s3", "jpos_m_s3", "apos_m_s2", "jneg_m_s3", "wear_J"};
  f.cells.assign(3 * f.x_count(), TrajectoryCell{});
  for (std::size_t ix = 0; ix < f.x_count(); ++ix) {
    const std::size_t k = settings.point_index(CampaignPoint{map.from_gear, map.to_gear, map.shift_speeds_rpm[ix]});
    if (k >= outcomes.size() || !outcomes[k] || !outcomes[k]->ok) return std::nullopt;
    for (std::size_t m = 0; m < 3; ++m) {
      const CampaignPick& p = outcomes[k]->picks[m];
      f.at(static_cast<tcu::DrivingMode>(m), 0, ix) = TrajectoryCell{
          p.t1_ms, p.t2_ms, p.t3_ms, {p.tsyn_ms, p.D_m_s3, p.jpos_m_s3, p.apos_m_s2, p.jneg_m_s3, p.wear_J}};
    }
  }
  return f;
}

std::string format_front_csv(const CampaignSettings& settings, const CampaignPoint& point, const PointOutcome& o) {
  std::string s = "# amtcal-front 1\n# point=" + point.id() + "\n# from_gear=" + std::to_string(point.from_gear) +
                  "\n# to_gear=" + std::to_string(point.to_gear) +
                  "\n# shift_speed_rpm=" + format_double_exact(point.shift_speed_rpm) +
                  "\n# source=" + source_text(settings) + "\n# evaluations=" + std::to_string(o.evaluations) +
                  "\n# pick_rule=" + opt::kFrontPickRule + "\nt1_ms,t2_ms,t3_ms,D_m_s3,tsyn_ms,pick\n";
  for (std::size_t i = 0; i < o.front.size(); ++i) {
    const opt::Individual& p = o.front[i];
    std::string pick;
    for (std::size_t m = 0; m < 3; ++m) {
      if (o.pick_index[m] == i) pick += (pick.empty() ? "" : "+") + std::string(kModeNames[m]);
    }
    s += format_double_exact(p.x[0]) + "," + format_double_exact(p.x[1]) + "," + format_double_exact(p.x[2]) + "," +
         format_double_exact(p.f[0]) + "," + format_double_exact(p.f[1]) + "," + pick + "\n";
  }
  return s;
}

}  // namespace amtcal::calib::jobs
