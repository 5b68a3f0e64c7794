#include "amtcal/calib/jobs/campaign_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "amtcal/calib/formats/input_error.hpp"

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
  const opt::MooResult r = opt::run_moo(opt::parse_algorithm(s.optimizer.algorithm), evaluator, s.optimizer.population,
                                        opt::parse_mutation_preset(s.optimizer.mutation), rc);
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
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a campaign point state: ") + e.what());
  }
  // Every value read through `read`, so a message names its key.
  const auto read = [&j](const std::string& key, const auto& as) {
    try {
      return as(j.at(key));
    } catch (const std::exception& e) {
      throw std::runtime_error(key + ": " + e.what());
    }
  };
  // Counts are non-negative integers: a negative one would wrap around as an unsigned.
  const auto count = [](const nlohmann::json& v) {
    if (!v.is_number_unsigned()) throw std::runtime_error("a count must be an integer >= 0");
    return v.get<std::uint64_t>();
  };
  try {
    if (read("schema", [](const nlohmann::json& v) { return v.get<std::string>(); }) != "amtcal-campaign-point 1") {
      throw std::runtime_error("schema: not 'amtcal-campaign-point 1'");
    }
    PointOutcome o;
    o.point_id = read("point", [](const nlohmann::json& v) { return v.get<std::string>(); });
    o.fingerprint = read("fingerprint", [](const nlohmann::json& v) { return v.get<std::string>(); });
    o.ok = read("ok", [](const nlohmann::json& v) { return v.get<bool>(); });
    o.attempt_failures =
        read("attempt_failures", [](const nlohmann::json& v) { return v.get<std::vector<std::string>>(); });
    o.front = read("front", [](const nlohmann::json& v) {
      std::vector<opt::Individual> front;
      for (const nlohmann::json& i : v) front.push_back({i.at("x").get<opt::Vector>(), i.at("f").get<opt::Vector>()});
      return front;
    });
    read("picks", [&o](const nlohmann::json& v) {
      if (!v.is_array() || v.size() != 3) throw std::runtime_error("three picks expected");
      for (std::size_t m = 0; m < 3; ++m) o.picks[m] = pick_from_json(v[m]);
      return 0;
    });
    read("pick_index", [&o, &count](const nlohmann::json& v) {
      if (!v.is_array() || v.size() != 3) throw std::runtime_error("three indices expected");
      for (std::size_t m = 0; m < 3; ++m) o.pick_index[m] = static_cast<std::size_t>(count(v[m]));
      return 0;
    });
    o.evaluations = read("evaluations", count);
    o.failed_evaluations = read("failed_evaluations", count);
    o.generations = static_cast<std::size_t>(read("generations", count));
    o.stop_reason = read("stop_reason", [](const nlohmann::json& v) { return v.get<std::string>(); });
    // Clamped into int (beyond any retries setting, so validate_point_state still rejects it).
    o.attempts = static_cast<int>(std::min<std::uint64_t>(read("attempts", count), 1000));
    o.wall_s = read("wall_s", [](const nlohmann::json& v) { return v.get<double>(); });
    return o;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a campaign point state: ") + e.what());
  }
}

void validate_point_state(const PointOutcome& o, const CampaignSettings& settings, const CampaignPoint& point,
                          const std::string& file) {
  const auto fail = [&file](const std::string& key, const std::string& reason) {
    throw InputError(file, 0, 0, key, reason);
  };
  if (o.point_id != point.id()) fail("point", "'" + o.point_id + "' is not " + point.id());
  if (o.fingerprint != settings.fingerprint(point)) fail("fingerprint", "written for other settings");
  if (!o.ok) fail("ok", "not a finished point");
  if (o.attempts < 1 || o.attempts > settings.retries + 1) {
    fail("attempts", std::to_string(o.attempts) + " is outside 1 .. " + std::to_string(settings.retries + 1));
  }
  if (o.attempt_failures.size() != static_cast<std::size_t>(o.attempts - 1)) {
    fail("attempt_failures", "one line per failed attempt expected");
  }
  if (o.front.empty()) fail("front", "empty");
  for (std::size_t i = 0; i < o.front.size(); ++i) {
    const std::string key = "front[" + std::to_string(i) + "]";
    const std::string why = opt::ShiftProblem::decision_error(o.front[i].x, settings.optimizer.decision_step_ms);
    if (!why.empty()) fail(key + ".x", why);
    if (o.front[i].f.size() != 2) fail(key + ".f", "(D, tsyn) expected");
    for (double v : o.front[i].f) {
      if (!std::isfinite(v)) fail(key + ".f", "not finite");
    }
  }
  const opt::FrontPicks picks = opt::pick_front(opt::objectives_of(o.front));
  const std::array<std::size_t, 3> expected{picks.comfort, picks.middle, picks.sport};
  for (std::size_t m = 0; m < 3; ++m) {
    const std::string index_key = "pick_index[" + std::to_string(m) + "]";
    if (o.pick_index[m] >= o.front.size()) {
      fail(index_key,
           std::to_string(o.pick_index[m]) + " is outside the front (" + std::to_string(o.front.size()) + " points)");
    }
    if (o.pick_index[m] != expected[m])
      fail(index_key, "not the pick of the front (" + std::string(opt::kFrontPickRule) + ")");
    const CampaignPick& p = o.picks[m];
    const std::string key = "picks[" + std::to_string(m) + "]";
    if (opt::Vector{p.t1_ms, p.t2_ms, p.t3_ms} != o.front[o.pick_index[m]].x) {
      fail(key, "t1_ms, t2_ms, t3_ms differ from the front point it picks");
    }
    for (double v : {p.tsyn_ms, p.D_m_s3, p.jpos_m_s3, p.apos_m_s2, p.jneg_m_s3, p.wear_J}) {
      if (!std::isfinite(v)) fail(key, "a criterion is not finite");
    }
  }
  const CampaignOptimizer& opt = settings.optimizer;
  if (opt.max_generations > 0 && o.generations > opt.max_generations) {
    fail("generations",
         std::to_string(o.generations) + " exceeds max_generations " + std::to_string(opt.max_generations));
  }
  if (opt.max_evaluations > 0 && o.evaluations > opt.max_evaluations * static_cast<std::uint64_t>(o.attempts)) {
    fail("evaluations", std::to_string(o.evaluations) + " exceeds max_evaluations per attempt");
  }
  if (o.failed_evaluations > o.evaluations) fail("failed_evaluations", "exceeds evaluations");
  if (!std::isfinite(o.wall_s) || o.wall_s < 0.0) fail("wall_s", "not a finite time >= 0");
}

}  // namespace amtcal::calib::jobs
