#include "amtcal/calib/opt/moo_comparison.hpp"

#include "amtcal/calib/opt/coverage_metric.hpp"
#include "amtcal/calib/opt/front_distance_metrics.hpp"
#include "amtcal/calib/opt/hypervolume.hpp"
#include "amtcal/calib/opt/pareto_archive.hpp"

namespace amtcal::calib::opt {

std::vector<ComparisonRow> score_runs(const std::vector<ComparisonRun>& runs, const Vector& reference_point,
                                      const std::vector<Vector>& analytic_front) {
  std::vector<std::vector<Vector>> fronts;
  for (const ComparisonRun& r : runs) fronts.push_back(objectives_of(r.result.front));
  const std::vector<Vector> p_star = combined_front(fronts);  // eq. 5.17's P*
  std::vector<ComparisonRow> rows;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ComparisonRun& r = runs[i];
    ComparisonRow row;
    row.algorithm = r.result.algorithm;
    row.problem = r.problem;
    row.seed = r.seed;
    row.evaluations = r.result.evaluations;
    row.simulations = r.result.simulations;
    row.wall_s = r.wall_s;
    row.hypervolume = hypervolume(fronts[i], reference_point);
    if (!analytic_front.empty() && !fronts[i].empty()) row.igd = igd(fronts[i], analytic_front);
    if (!fronts[i].empty()) row.convergence = convergence_metric(fronts[i], p_star);
    std::vector<Vector> others;
    for (std::size_t j = 0; j < runs.size(); ++j) {
      if (j != i && runs[j].seed == r.seed && runs[j].problem == r.problem &&
          runs[j].result.algorithm != r.result.algorithm) {
        others.insert(others.end(), fronts[j].begin(), fronts[j].end());
      }
    }
    if (!others.empty()) row.coverage = coverage(fronts[i], others);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace amtcal::calib::opt
