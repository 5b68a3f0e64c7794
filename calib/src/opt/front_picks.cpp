#include "amtcal/calib/opt/front_picks.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "amtcal/calib/opt/nondominated_sort.hpp"

namespace amtcal::calib::opt {

const char* const kFrontPickRule =
    "comfort = min D; sport = min tsyn; middle = knee: of the other non-dominated points the one with the largest "
    "signed distance towards the ideal point from the line joining the two ends, both objectives normalized to "
    "[0, 1] by the front's ranges (ties: the most balanced |D' - tsyn'|, then the lower index); middle = comfort "
    "when the front has only its two ends; dominated points are never picked";

namespace {

constexpr double kTie = 1e-12;

void check_input(const std::vector<Vector>& f) {
  if (f.empty()) throw std::invalid_argument("front picks: the front is empty");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i].size() != 2) {
      throw std::invalid_argument("front picks: point " + std::to_string(i) + " has " + std::to_string(f[i].size()) +
                                  " objectives, expected 2 (D, tsyn)");
    }
    if (!std::isfinite(f[i][0]) || !std::isfinite(f[i][1])) {
      throw std::invalid_argument("front picks: point " + std::to_string(i) + " has a non-finite objective");
    }
  }
}

/// The member of `candidates` with the smallest f[primary], ties by f[secondary], then index
/// (candidates are in ascending index order).
std::size_t argmin(const std::vector<Vector>& f, const std::vector<std::size_t>& candidates, std::size_t primary,
                   std::size_t secondary) {
  std::size_t best = candidates.front();
  for (std::size_t i : candidates) {
    const bool lower = f[i][primary] < f[best][primary];
    const bool tie_lower = f[i][primary] == f[best][primary] && f[i][secondary] < f[best][secondary];
    if (lower || tie_lower) best = i;
  }
  return best;
}

}  // namespace

FrontPicks pick_front(const std::vector<Vector>& f) {
  check_input(f);
  const std::vector<std::size_t> nd = nondominated_indices(f);
  FrontPicks picks;
  picks.comfort = argmin(f, nd, 0, 1);
  picks.sport = argmin(f, nd, 1, 0);
  picks.middle = picks.comfort;

  // Normalize by the non-dominated set's ranges: the comfort end becomes (0, 1), the sport
  // end (1, 0), and the end-to-end line is D' + t' = 1.
  const double d_min = f[picks.comfort][0];
  const double d_range = f[picks.sport][0] - d_min;
  const double t_min = f[picks.sport][1];
  const double t_range = f[picks.comfort][1] - t_min;
  if (!(d_range > 0.0) || !(t_range > 0.0)) return picks;  // one distinct point

  double best_distance = 0.0;
  double best_balance = 0.0;
  bool found = false;
  for (std::size_t i : nd) {
    if (i == picks.comfort || i == picks.sport) continue;
    // A copy of an end (identical objectives) is that end, not a knee.
    if (f[i] == f[picks.comfort] || f[i] == f[picks.sport]) continue;
    const double d = (f[i][0] - d_min) / d_range;
    const double t = (f[i][1] - t_min) / t_range;
    // Signed distance from D' + t' = 1, positive towards the ideal point (0, 0).
    const double distance = (1.0 - d - t) / std::sqrt(2.0);
    const double balance = std::fabs(d - t);
    const bool farther = distance > best_distance + kTie;
    const bool tie_balanced = std::fabs(distance - best_distance) <= kTie && balance < best_balance - kTie;
    if (!found || farther || tie_balanced) {
      picks.middle = i;
      best_distance = distance;
      best_balance = balance;
      found = true;
    }
  }
  picks.knee_distance = best_distance;
  return picks;
}

}  // namespace amtcal::calib::opt
