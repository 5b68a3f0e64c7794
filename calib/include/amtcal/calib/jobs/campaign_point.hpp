// One operating point of a campaign: the configured optimizer (MLIA with GP-HM by default)
// on the SiL shift problem (p = (t1, t2, t3) -> (D, tsyn), calib/problems/shift_problem) at that
// point, the comfort / middle / sport picks of its front (calib/opt/front_picks), and every
// criterion of the picks from one more SiL run each. A failing attempt (the bench cannot
// settle, no evaluation completes the shift) is retried with the next attempt's seed.
//
// The outcome serializes to JSON text whose numbers read back exactly: it is the point's
// resume state and what an MPI rank sends to rank 0, so all outputs come from the same bytes.
#ifndef AMTCAL_CALIB_JOBS_CAMPAIGN_POINT_HPP
#define AMTCAL_CALIB_JOBS_CAMPAIGN_POINT_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "amtcal/calib/jobs/campaign_config.hpp"
#include "amtcal/calib/opt/individual.hpp"

namespace amtcal::calib::jobs {

/// A picked trajectory and the criteria the SiL shift gives for it.
struct CampaignPick {
  double t1_ms = 0.0, t2_ms = 0.0, t3_ms = 0.0;
  double tsyn_ms = 0.0, D_m_s3 = 0.0, jpos_m_s3 = 0.0, apos_m_s2 = 0.0, jneg_m_s3 = 0.0, wear_J = 0.0;
};

struct PointOutcome {
  std::string point_id;
  std::string fingerprint;  ///< CampaignSettings::fingerprint at the time it ran
  bool ok = false;
  std::vector<std::string> attempt_failures;  ///< one line per failed attempt
  std::vector<opt::Individual> front;         ///< completed shifts only, sorted by tsyn then D; f = (D, tsyn)
  std::array<CampaignPick, 3> picks{};        ///< tcu::DrivingMode order: comfort, middle, sport
  std::array<std::size_t, 3> pick_index{};    ///< into front
  std::uint64_t evaluations = 0;              ///< optimizer evaluations of every attempt (local search included)
  std::uint64_t failed_evaluations = 0;       ///< of those, shifts that did not complete
  std::size_t generations = 0;                ///< of the successful attempt
  std::string stop_reason;
  int attempts = 0;
  double wall_s = 0.0;  ///< not part of any compared output
};

/// Runs the point with its retries; never throws for a failing point (ok = false then).
PointOutcome run_campaign_point(const CampaignSettings& settings, const CampaignPoint& point);

std::string point_outcome_to_json(const PointOutcome& o);
/// std::runtime_error on text that is not a point outcome.
PointOutcome point_outcome_from_json(const std::string& text);

/// The one check of a point's resume state (`file`, read with point_outcome_from_json) before it
/// is reused for `point` of `settings`: the point and fingerprint match, it is a finished point
/// (ok, 1 .. retries + 1 attempts), the front is non-empty with every x three finite durations
/// in the decision box on the decision grid and every f two finite objectives, the pick indices
/// are the picks of that front (front_picks.hpp) and each pick's durations those of its front
/// point with finite criteria, and the counts are within the configured budget. Throws an
/// InputError naming file and the first wrong key (e.g. `front[2].x`).
void validate_point_state(const PointOutcome& o, const CampaignSettings& settings, const CampaignPoint& point,
                          const std::string& file);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_CAMPAIGN_POINT_HPP
