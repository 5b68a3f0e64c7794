#include "amtcal/calib/jobs/campaign_point.hpp"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "amtcal/calib/opt/front_picks.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/problems/shift_problem.hpp"

namespace amtcal::calib::jobs {
namespace {

CampaignPick pick_from_run(const opt::Vector& x, const ShiftCriteria& c) {
  CampaignPick p;
  p.t1_ms = x[0];
  p.t2_ms = x[1];
  p.t3_ms = x[2];
  p.tsyn_ms = c.tsyn_ms;
  p.D_m_s3 = c.D_m_s3;
  p.jpos_m_s3 = c.jpos_m_s3;
  p.apos_m_s2 = c.apos_m_s2;
  p.jneg_m_s3 = c.jneg_m_s3;
  p.wear_J = c.wear_J.value_or(0.0);
  return p;
}

/// One attempt; throws std::runtime_error (or what the bench throws) when it fails.
void attempt(const CampaignSettings& s, const CampaignPoint& point, int attempt_no, PointOutcome& out) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  const SyncBenchSetup setup = s.bench_for(point);
  const opt::ShiftProblem problem(params, setup, s.run);  // settles the bench (may throw)
  // One evaluation thread per point: points, not evaluations, are what runs in parallel.
  opt::BatchEvaluator evaluator(problem, 1);
  opt::RunControl rc;
  rc.seed = s.point_seed(point, attempt_no);
  rc.max_generations = s.optimizer.max_generations;
  rc.max_evaluations = s.optimizer.max_evaluations;
  rc.coverage_successive = s.optimizer.coverage_successive;
  rc.coverage_threshold = s.optimizer.coverage_threshold;
  if (s.optimizer.decision_step_ms > 0.0) rc.decision_step = {s.optimizer.decision_step_ms};
  rc.record_history = false;
  const opt::MutationPreset preset =
      s.optimizer.mutation == "one-over-n" ? opt::MutationPreset::one_over_n : opt::MutationPreset::table_5_1;
  const opt::MooResult r =
      opt::run_moo(opt::parse_algorithm(s.optimizer.algorithm), evaluator, s.optimizer.population, preset, rc);
  out.evaluations += r.evaluations;
  out.failed_evaluations += r.failures;
  out.generations = r.generations;
  out.stop_reason = r.stop_reason;

  const opt::Vector worst = problem.worst_objectives();
  std::vector<opt::Individual> front;
  for (const opt::Individual& i : r.front) {
    if (i.f != worst) front.push_back(i);
  }
  if (front.empty()) {
    throw std::runtime_error("no evaluation completed the shift (" + std::to_string(r.failures) + " of " +
                             std::to_string(r.evaluations) + " failed)");
  }
  std::sort(front.begin(), front.end(), [](const opt::Individual& a, const opt::Individual& b) {
    return a.f[1] != b.f[1] ? a.f[1] < b.f[1] : (a.f[0] != b.f[0] ? a.f[0] < b.f[0] : a.x < b.x);
  });
  const opt::FrontPicks picks = opt::pick_front(opt::objectives_of(front));
  out.pick_index = {picks.comfort, picks.middle, picks.sport};
  // The picks' other criteria (jpos, apos, jneg, Wear): one more SiL run each from the same
  // pre-shift state, which reproduces D and tsyn exactly (the shift is deterministic).
  SyncShiftBench bench(params, setup, problem.pre_shift());
  for (std::size_t m = 0; m < 3; ++m) {
    const opt::Vector& x = front[out.pick_index[m]].x;
    SyncShiftRun run = s.run;
    run.t1_ms = x[0];
    run.t2_ms = x[1];
    run.t3_ms = x[2];
    run.stop_once_evaluated = true;  // only the criteria are needed
    const SyncShiftResult res = bench.run(run);
    const std::string why = res.failure(setup.to_gear);
    if (!why.empty()) throw std::runtime_error("re-run of a pick failed: " + why);
    out.picks[m] = pick_from_run(x, res.criteria);
  }
  out.front = std::move(front);
}

nlohmann::json pick_json(const CampaignPick& p) {
  return {{"t1_ms", p.t1_ms},         {"t2_ms", p.t2_ms},         {"t3_ms", p.t3_ms},
          {"tsyn_ms", p.tsyn_ms},     {"D_m_s3", p.D_m_s3},       {"jpos_m_s3", p.jpos_m_s3},
          {"apos_m_s2", p.apos_m_s2}, {"jneg_m_s3", p.jneg_m_s3}, {"wear_J", p.wear_J}};
}

CampaignPick pick_from_json(const nlohmann::json& j) {
  CampaignPick p;
  p.t1_ms = j.at("t1_ms").get<double>();
  p.t2_ms = j.at("t2_ms").get<double>();
  p.t3_ms = j.at("t3_ms").get<double>();
  p.tsyn_ms = j.at("tsyn_ms").get<double>();
  p.D_m_s3 = j.at("D_m_s3").get<double>();
  p.jpos_m_s3 = j.at("jpos_m_s3").get<double>();
  p.apos_m_s2 = j.at("apos_m_s2").get<double>();
  p.jneg_m_s3 = j.at("jneg_m_s3").get<double>();
  p.wear_J = j.at("wear_J").get<double>();
  return p;
}

}  // namespace

PointOutcome run_campaign_point(const CampaignSettings& settings, const CampaignPoint& point) {
  const auto t0 = std::chrono::steady_clock::now();
  PointOutcome out;
  out.point_id = point.id();
  out.fingerprint = settings.fingerprint(point);
  for (int a = 0; a <= settings.retries && !out.ok; ++a) {
    out.attempts = a + 1;
    try {
      attempt(settings, point, a, out);
      out.ok = true;
    } catch (const std::exception& e) {
      out.attempt_failures.push_back("attempt " + std::to_string(a + 1) + ": " + e.what());
    }
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string point_outcome_to_json(const PointOutcome& o) {
  nlohmann::json front = nlohmann::json::array();
  for (const opt::Individual& i : o.front) front.push_back({{"x", i.x}, {"f", i.f}});
  nlohmann::json picks = nlohmann::json::array();
  for (const CampaignPick& p : o.picks) picks.push_back(pick_json(p));
  const nlohmann::json j{{"schema", "amtcal-campaign-point 1"},
                         {"point", o.point_id},
                         {"fingerprint", o.fingerprint},
                         {"ok", o.ok},
                         {"attempt_failures", o.attempt_failures},
                         {"front", front},
                         {"picks", picks},
                         {"pick_index", o.pick_index},
                         {"evaluations", o.evaluations},
                         {"failed_evaluations", o.failed_evaluations},
                         {"generations", o.generations},
                         {"stop_reason", o.stop_reason},
                         {"attempts", o.attempts},
                         {"wall_s", o.wall_s}};
  return j.dump(1) + "\n";  // nlohmann writes the shortest text that reads back to the same double
}

PointOutcome point_outcome_from_json(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("schema").get<std::string>() != "amtcal-campaign-point 1") throw std::runtime_error("unknown schema");
    PointOutcome o;
    o.point_id = j.at("point").get<std::string>();
    o.fingerprint = j.at("fingerprint").get<std::string>();
    o.ok = j.at("ok").get<bool>();
    o.attempt_failures = j.at("attempt_failures").get<std::vector<std::string>>();
    for (const nlohmann::json& i : j.at("front")) {
      o.front.push_back({i.at("x").get<opt::Vector>(), i.at("f").get<opt::Vector>()});
    }
    const nlohmann::json& picks = j.at("picks");
    if (picks.size() != 3) throw std::runtime_error("three picks expected");
    for (std::size_t m = 0; m < 3; ++m) o.picks[m] = pick_from_json(picks[m]);
    o.pick_index = j.at("pick_index").get<std::array<std::size_t, 3>>();
    o.evaluations = j.at("evaluations").get<std::uint64_t>();
    o.failed_evaluations = j.at("failed_evaluations").get<std::uint64_t>();
    o.generations = j.at("generations").get<std::size_t>();
    o.stop_reason = j.at("stop_reason").get<std::string>();
    o.attempts = j.at("attempts").get<int>();
    o.wall_s = j.at("wall_s").get<double>();
    return o;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a campaign point state: ") + e.what());
  }
}

}  // namespace amtcal::calib::jobs
