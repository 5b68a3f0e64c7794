#include "amtcal/calib/jobs/campaign_job.hpp"

#include <fmt/core.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/opt/front_picks.hpp"

namespace amtcal::calib::jobs {
namespace {

namespace fs = std::filesystem;

/// The point's resume state if its file exists, is one (point_outcome_from_json) and passes
/// validate_point_state; otherwise nullopt and, for a damaged file, why it is not reused (the
/// point is then computed again and the file replaced). A state of other settings (another
/// fingerprint) is expected after a change of the campaign and is no damage.
std::optional<PointOutcome> read_state(const fs::path& path, const CampaignSettings& s, const CampaignPoint& p,
                                       std::string& why_not) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buf;
  buf << in.rdbuf();
  try {
    PointOutcome o = point_outcome_from_json(buf.str());
    validate_point_state(o, s, p, path.string());
    return o;
  } catch (const InputError& e) {
    if (e.field() != "fingerprint") why_not = e.what();
  } catch (const std::exception& e) {
    why_not = path.string() + ": " + e.what();
  }
  return std::nullopt;
}

std::string pick_text(const CampaignPick& p) {
  return fmt::format("{:g}/{:g}/{:g} D {:.3f} tsyn {:.1f}", p.t1_ms, p.t2_ms, p.t3_ms, p.D_m_s3, p.tsyn_ms);
}

std::string summary_text(const CampaignSettings& s, const PointDistribution& d, const CampaignReport& r,
                         const std::vector<std::optional<PointOutcome>>& outcomes) {
  std::string t = fmt::format(
      "amtcal-calib campaign '{}': {} operating points ({} resumed, {} optimized now, {} failed), {} of {} maps "
      "written\n",
      s.name, r.points, r.resumed, r.computed, r.failed, r.maps_written.size(), s.maps.size());
  t += "distribution: " + d.describe() + "\n";
  t += fmt::format("optimizer: {}, population {}, max_generations {}, max_evaluations {}, seed {}, retries {}\n",
                   s.optimizer.algorithm, s.optimizer.population, s.optimizer.max_generations,
                   s.optimizer.max_evaluations, s.seed, s.retries);
  t += fmt::format("bench: synchronizer shift, clutch open, controller {}, road grade {:.4f} rad\n",
                   controller_name(s.run.controller), s.bench.road_grade_rad);
  t += std::string("picks: ") + opt::kFrontPickRule + "\n";
  t += fmt::format(
      "SiL evaluations in this run: {} (optimizer, local search included; plus 3 re-runs per point for the "
      "picks' criteria)\nwall time: {:.1f} s\n\n",
      r.evaluations, r.wall_s);
  t += fmt::format("{:<16} {:>6} {:>5} {:>6}  {:<34} {:<34} {:<34}\n", "point", "evals", "gens", "front", "comfort",
                   "middle", "sport");
  std::string failures;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const std::optional<PointOutcome>& o = outcomes[i];
    if (!o) continue;
    for (const std::string& f : o->attempt_failures) failures += "  " + o->point_id + " " + f + "\n";
    if (!o->ok) {
      t += fmt::format("{:<16} {:>6} {:>5} {:>6}  FAILED after {} attempts\n", o->point_id, o->evaluations, "-", "-",
                       o->attempts);
      continue;
    }
    t += fmt::format("{:<16} {:>6} {:>5} {:>6}  {:<34} {:<34} {:<34}\n", o->point_id, o->evaluations, o->generations,
                     o->front.size(), pick_text(o->picks[0]), pick_text(o->picks[1]), pick_text(o->picks[2]));
  }
  t += "\nmaps written (maps/, maps.dcm):";
  for (const std::string& m : r.maps_written) t += " " + m;
  t += "\n";
  if (!r.maps_missing.empty()) {
    t += "maps NOT written (a point failed):";
    for (const std::string& m : r.maps_missing) t += " " + m;
    t += "\n";
  }
  if (!failures.empty()) t += "failed attempts (retried):\n" + failures;
  if (!r.outputs_replaced) {
    t += "outputs NOT replaced (a point failed): maps/, maps.dcm, fronts/, summary.txt and config.toml are the "
         "previous run's; finished points are kept in state/\n";
  }
  return t;
}

}  // namespace

CampaignReport run_campaign(const CampaignSettings& settings, const CampaignRunOptions& options,
                            PointDistribution& distribution, const std::function<void(const std::string&)>& progress,
                            const PointRunner& runner) {
  const auto t0 = std::chrono::steady_clock::now();
  CampaignReport report;
  report.points = settings.points.size();
  const fs::path& out = options.out_dir;
  const fs::path state_dir = out / "state";
  std::vector<std::optional<PointOutcome>> outcomes(settings.points.size());
  std::vector<std::size_t> pending;
  if (distribution.is_writer()) {
    fs::create_directories(state_dir);
    for (std::size_t i = 0; i < settings.points.size(); ++i) {
      const CampaignPoint& p = settings.points[i];
      std::string why_not;
      std::optional<PointOutcome> o = read_state(state_dir / (p.id() + ".json"), settings, p, why_not);
      if (o) {
        outcomes[i] = std::move(o);
        ++report.resumed;
      } else {
        if (!why_not.empty() && progress) {
          progress(why_not + " (damaged state: the point is computed again)");
        }
        pending.push_back(i);
      }
    }
  }
  pending = distribution.share(pending);
  // Safe point: before a point starts. A point not started on a stop request gives "".
  const ComputePoint compute = [&](std::size_t i) {
    if (stop_requested(options.stop) != 0) return std::string();
    return point_outcome_to_json(runner(settings, settings.points[i]));
  };
  const PointDone done = [&](std::size_t i, const std::string& text) {
    if (text.empty()) return;
    PointOutcome o = point_outcome_from_json(text);
    if (o.ok) write_file_atomically(state_dir / (o.point_id + ".json"), text);
    ++report.computed;
    report.evaluations += o.evaluations;
    if (!o.ok) ++report.failed;
    if (progress) {
      progress(fmt::format("{} ({}/{}): {}, {} evaluations, {:.1f} s", o.point_id, report.computed, pending.size(),
                           o.ok ? "done" : "FAILED: " + o.attempt_failures.back(), o.evaluations, o.wall_s));
    }
    outcomes[i] = std::move(o);
  };
  distribution.run(pending, compute, done);
  if (const int sig = stop_requested(options.stop)) {
    throw Interrupted(sig, fmt::format("campaign stopped after {} of {} pending points (kept in {}; run again to "
                                       "resume); maps, fronts and summary as they were",
                                       report.computed, pending.size(), state_dir.string()));
  }
  if (!distribution.is_writer()) return report;

  // The outputs as one set: a reader never sees maps, DCM and fronts of different runs.
  OutputSet set(out, {"maps", "maps.dcm", "fronts", "summary.txt", "config.toml"});
  std::vector<TrajectoryMapFile> maps;
  for (const CampaignMap& m : settings.maps) {
    std::optional<TrajectoryMapFile> f = campaign_map(settings, m, outcomes, options.provenance);
    if (!f) {
      report.maps_missing.push_back(m.name());
      continue;
    }
    set.write(fs::path("maps") / (m.name() + ".csv"), format_map_csv(*f));
    report.maps_written.push_back(m.name());
    maps.push_back(std::move(*f));
  }
  for (std::size_t i = 0; i < settings.points.size(); ++i) {
    if (outcomes[i] && outcomes[i]->ok) {
      set.write(fs::path("fronts") / (settings.points[i].id() + ".csv"),
                format_front_csv(settings, settings.points[i], *outcomes[i]));
    }
  }
  set.write("maps.dcm", format_dcm(maps));
  set.write("config.toml", options.config_text);
  // An incomplete set replaces nothing: a previous set keeps every map it has.
  report.outputs_replaced = report.complete() || !set.has_previous();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.summary = summary_text(settings, distribution, report, outcomes);
  if (report.outputs_replaced) {
    set.write("summary.txt", report.summary);
    set.commit();
  }
  return report;
}

}  // namespace amtcal::calib::jobs
