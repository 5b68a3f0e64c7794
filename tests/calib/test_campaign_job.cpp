// The campaign job on a tiny grid in SiL: maps that parse back and agree with the fronts and
// a fresh SiL run, the picks' order (comfort smoothest, sport quickest), the DCM export read back
// by a parser written here, identical files for 1 and 2 threads, resume without recomputing, and
// a really failing point (no accumulator pressure) retried, reported and not fatal to the rest;
// damaged resume state named by file and key and computed again; a campaign whose points all
// fail leaving the previous outputs byte-identical; the output set replaced as a whole.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/map_csv.hpp"
#include "amtcal/calib/jobs/campaign_job.hpp"
#include "amtcal/calib/opt/front_picks.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "calib_cli_runner.hpp"
#include "output_dir_checks.hpp"
#include "scratch_dir.hpp"
#include "text_file.hpp"

using namespace amtcal::calib;
using namespace amtcal::calib::jobs;
namespace fs = std::filesystem;

namespace {

using amtcal::test::read_text;

CampaignSettings tiny() {
  CampaignSettings s;
  s.name = "test";
  s.seed = 3;
  s.retries = 1;
  s.maps = {CampaignMap{1, 2, amtcal::tcu::ShiftKind::PowerUpshift, {1500.0, 2500.0}}};
  s.points = {CampaignPoint{1, 2, 1500.0}, CampaignPoint{1, 2, 2500.0}};
  s.optimizer.population = 6;
  s.optimizer.max_generations = 1;
  s.optimizer.max_evaluations = 14;
  return s;
}

/// A path in this process's scratch directory (removed at exit); not created.
fs::path fresh_dir(const std::string& name) {
  static const amtcal::test::ScratchDir scratch("campaign");
  return scratch / name;
}

CampaignRunOptions options(const fs::path& dir) {
  return CampaignRunOptions{dir, {"2026-01-01T00:00:00Z", "test"}, "# config\n", {}};
}

/// Every output file but the summary (wall times) and the state (wall times), by relative path.
std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel != "summary.txt" && rel.rfind("state", 0) != 0) files[rel] = read_text(e.path());
  }
  return files;
}

/// A small DCM reader: KENNLINIE name n / ST/X values / WERT values / END.
std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> parse_dcm(const std::string& text) {
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> out;
  std::istringstream in(text);
  std::string line, current;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "KENNLINIE") {
      l >> current;
    } else if (word == "ST/X" || word == "WERT") {
      double v;
      while (l >> v) (word == "ST/X" ? out[current].first : out[current].second).push_back(v);
    } else if (word == "END") {
      current.clear();
    }
  }
  return out;
}

/// A finished point's state written by hand: a three-point front with D falling as tsyn rises,
/// its picks by the pick rule, everything else consistent with the settings.
PointOutcome hand_state(const CampaignSettings& s, const CampaignPoint& p) {
  PointOutcome o;
  o.point_id = p.id();
  o.fingerprint = s.fingerprint(p);
  o.ok = true;
  o.attempts = 1;
  o.front = {{{100.0, 150.0, 100.0}, {3.0, 300.0}},
             {{120.0, 180.0, 90.0}, {2.0, 350.0}},
             {{150.0, 200.0, 120.0}, {1.0, 400.0}}};
  const opt::FrontPicks picks = opt::pick_front(opt::objectives_of(o.front));
  o.pick_index = {picks.comfort, picks.middle, picks.sport};
  for (std::size_t m = 0; m < 3; ++m) {
    const opt::Individual& i = o.front[o.pick_index[m]];
    o.picks[m] = CampaignPick{i.x[0], i.x[1], i.x[2], i.f[1], i.f[0], 10.0, 2.0, 8.0, 0.5};
  }
  o.evaluations = 6;
  o.generations = 1;
  o.stop_reason = "evaluation budget";
  return o;
}

/// The key an InputError of validate_point_state names for o (and that it names the file).
std::string rejected_key(const PointOutcome& o, const CampaignSettings& s, const CampaignPoint& p) {
  try {
    validate_point_state(o, s, p, "state/x.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "state/x.json");
    EXPECT_EQ(std::string(e.what()).rfind("state/x.json: " + e.field() + ": ", 0), 0U) << e.what();
    return e.field();
  }
  return "(accepted)";
}

class CountingRunner {
 public:
  PointOutcome operator()(const CampaignSettings& s, const CampaignPoint& p) {
    ++calls;
    return run_campaign_point(s, p);
  }
  std::atomic<int> calls{0};
};

}  // namespace

TEST(CampaignJob, MapsFrontsDcmAgreeWithSilAndAreIndependentOfThreadsAndResume) {
  const CampaignSettings s = tiny();
  const fs::path one = fresh_dir("one"), two = fresh_dir("two");
  LocalDistribution d1(1), d2(2);
  const CampaignReport r1 = run_campaign(s, options(one), d1, nullptr);
  ASSERT_TRUE(r1.complete()) << r1.summary;
  EXPECT_EQ(r1.computed, 2U);
  EXPECT_EQ(r1.evaluations, 28U) << "the budget is per point";
  const CampaignReport r2 = run_campaign(s, options(two), d2, nullptr);
  ASSERT_TRUE(r2.complete());
  const auto files = outputs(one);
  EXPECT_EQ(files, outputs(two)) << "1 and 2 threads must give identical files";
  ASSERT_EQ(files.count("maps/shift_1_2_power_upshift.csv"), 1U);
  ASSERT_EQ(files.count("fronts/1-2_1500rpm.csv"), 1U);
  ASSERT_EQ(files.count("maps.dcm"), 1U);

  // The map parses with the strict reader and carries the provenance.
  const TrajectoryMapFile map = read_map_csv(one / "maps/shift_1_2_power_upshift.csv");
  EXPECT_EQ(map.created, "2026-01-01T00:00:00Z");
  EXPECT_EQ(map.tool_version, "test");
  EXPECT_NE(map.source.find("campaign test (seed 3"), std::string::npos);
  ASSERT_EQ(map.x_shift_speed_rpm, (std::vector<double>{1500.0, 2500.0}));
  ASSERT_EQ(map.criteria_columns.size(), 6U);
  ASSERT_EQ(map.criteria_columns[0], "tsyn_ms");
  ASSERT_EQ(map.criteria_columns[1], "D_m_s3");

  for (std::size_t ix = 0; ix < 2; ++ix) {
    const CampaignPoint p = s.points[ix];
    const auto cell = [&](amtcal::tcu::DrivingMode m) { return map.at(m, 0, ix); };
    const TrajectoryCell c = cell(amtcal::tcu::DrivingMode::Comfort), m = cell(amtcal::tcu::DrivingMode::Middle),
                         sp = cell(amtcal::tcu::DrivingMode::Sport);
    // Picks of a front: comfort smoothest, sport quickest (D first, tsyn second criterion).
    EXPECT_LE(c.criteria[1], m.criteria[1]);
    EXPECT_LE(m.criteria[1], sp.criteria[1]);
    EXPECT_GE(c.criteria[0], m.criteria[0]);
    EXPECT_GE(m.criteria[0], sp.criteria[0]);
    // Each pick is a member of the point's front with the same (D, tsyn), and the front is
    // mutually non-dominated.
    const PointOutcome o = point_outcome_from_json(read_text(one / "state" / (p.id() + ".json")));
    ASSERT_TRUE(o.ok);
    for (const opt::Individual& a : o.front) {
      for (const opt::Individual& b : o.front) EXPECT_FALSE(opt::dominates(a.f, b.f));
    }
    SyncShiftBench bench(amtcal::plant::lupo_amt_parameters(), s.bench_for(p));  // one settle per point
    for (const TrajectoryCell* t : {&c, &m, &sp}) {
      bool found = false;
      for (const opt::Individual& i : o.front) {
        if (i.x == opt::Vector{t->t1_ms, t->t2_ms, t->t3_ms}) {
          found = true;
          EXPECT_EQ(i.f[0], t->criteria[1]);
          EXPECT_EQ(i.f[1], t->criteria[0]);
        }
      }
      EXPECT_TRUE(found) << "pick not on the front";
      // An independent SiL run of the pick gives the map's predicted criteria.
      SyncShiftRun run;
      run.t1_ms = t->t1_ms;
      run.t2_ms = t->t2_ms;
      run.t3_ms = t->t3_ms;
      const SyncShiftResult res = bench.run(run);
      ASSERT_TRUE(res.completed(2)) << res.failure(2);
      EXPECT_EQ(res.criteria.tsyn_ms, t->criteria[0]);
      EXPECT_EQ(res.criteria.D_m_s3, t->criteria[1]);
      EXPECT_EQ(res.criteria.jneg_m_s3, t->criteria[4]);
      // Trajectory durations in the optimizer's box, whole milliseconds (decision grid 1 ms).
      for (double v : {t->t1_ms, t->t2_ms, t->t3_ms}) {
        EXPECT_GE(v, 75.0);
        EXPECT_LE(v, 250.0);
        EXPECT_EQ(v, std::round(v));
      }
    }
  }

  // The DCM export reads back to the map's values.
  const auto dcm = parse_dcm(files.at("maps.dcm"));
  EXPECT_EQ(dcm.size(), 9U);  // 3 modes x (t1, t2, t3)
  const auto& comfort_t2 = dcm.at("shift_1_2_power_upshift_comfort_t2_ms");
  EXPECT_EQ(comfort_t2.first, map.x_shift_speed_rpm);
  EXPECT_EQ(comfort_t2.second, (std::vector<double>{map.at(amtcal::tcu::DrivingMode::Comfort, 0, 0).t2_ms,
                                                    map.at(amtcal::tcu::DrivingMode::Comfort, 0, 1).t2_ms}));
  const auto& sport_t3 = dcm.at("shift_1_2_power_upshift_sport_t3_ms");
  EXPECT_EQ(sport_t3.second, (std::vector<double>{map.at(amtcal::tcu::DrivingMode::Sport, 0, 0).t3_ms,
                                                  map.at(amtcal::tcu::DrivingMode::Sport, 0, 1).t3_ms}));

  // Resume: nothing is computed again and the files are the same; a lost state file costs
  // exactly its point.
  CountingRunner counter;
  const PointRunner runner = [&](const CampaignSettings& a, const CampaignPoint& b) { return counter(a, b); };
  const CampaignReport again = run_campaign(s, options(one), d2, nullptr, runner);
  EXPECT_EQ(again.resumed, 2U);
  EXPECT_EQ(counter.calls.load(), 0);
  EXPECT_EQ(outputs(one), files);
  fs::remove(one / "state/1-2_2500rpm.json");
  const CampaignReport partly = run_campaign(s, options(one), d2, nullptr, runner);
  EXPECT_EQ(partly.resumed, 1U);
  EXPECT_EQ(counter.calls.load(), 1);
  EXPECT_EQ(outputs(one), files);
  // A changed budget does not reuse the old results (the smallest budget: one population).
  CampaignSettings changed = s;
  changed.optimizer.max_evaluations = changed.optimizer.population;
  const CampaignReport recomputed = run_campaign(changed, options(one), d2, nullptr, runner);
  EXPECT_EQ(recomputed.resumed, 0U);
  EXPECT_EQ(counter.calls.load(), 3);
}

TEST(CampaignJob, AFailingPointIsRetriedReportedAndNotFatal) {
  CampaignSettings s = tiny();
  s.maps.push_back(CampaignMap{2, 1, amtcal::tcu::ShiftKind::PowerDownshift, {6000.0, 7000.0}});
  s.points.push_back(CampaignPoint{2, 1, 6000.0});
  s.points.push_back(CampaignPoint{2, 1, 7000.0});
  s.optimizer.max_evaluations = 6;
  // 2->1 from 7000 1/min on a bench whose accumulator holds 5 bar: the synchronizer cannot
  // bring the input shaft up to the 1st-gear speed in time, no evaluation completes the shift.
  const PointRunner runner = [](const CampaignSettings& a, const CampaignPoint& p) {
    if (p.id() != "2-1_7000rpm") return run_campaign_point(a, p);
    CampaignSettings starved = a;
    starved.bench.accumulator_pressure_bar = 5.0;
    return run_campaign_point(starved, p);
  };
  const fs::path dir = fresh_dir("fail");
  LocalDistribution d(2);
  std::vector<std::string> lines;
  const CampaignReport r = run_campaign(
      s, options(dir), d, [&](const std::string& l) { lines.push_back(l); }, runner);
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.failed, 1U);
  EXPECT_EQ(r.computed, 4U);
  EXPECT_EQ(r.maps_written, std::vector<std::string>{"shift_1_2_power_upshift"});
  EXPECT_EQ(r.maps_missing, std::vector<std::string>{"shift_2_1_power_downshift"});
  EXPECT_TRUE(fs::exists(dir / "maps/shift_1_2_power_upshift.csv"));
  EXPECT_FALSE(fs::exists(dir / "maps/shift_2_1_power_downshift.csv"));
  EXPECT_TRUE(fs::exists(dir / "fronts/2-1_6000rpm.csv"));
  EXPECT_FALSE(fs::exists(dir / "state/2-1_7000rpm.json")) << "a failed point is not kept for resume";
  // Tried 1 + retries times, each attempt's cause in the summary.
  EXPECT_NE(r.summary.find("2-1_7000rpm attempt 1: no evaluation completed the shift (6 of 6 failed)"),
            std::string::npos)
      << r.summary;
  EXPECT_NE(r.summary.find("2-1_7000rpm attempt 2: no evaluation completed the shift"), std::string::npos);
  EXPECT_NE(r.summary.find("maps NOT written (a point failed): shift_2_1_power_downshift"), std::string::npos);
  // Resume tries the failed point again (and only it).
  std::atomic<int> calls{0};
  const CampaignReport again =
      run_campaign(s, options(dir), d, nullptr, [&](const CampaignSettings& a, const CampaignPoint& p) {
        ++calls;
        return run_campaign_point(a, p);
      });
  EXPECT_EQ(calls.load(), 1);
  EXPECT_TRUE(again.complete()) << again.summary;
  EXPECT_TRUE(fs::exists(dir / "maps/shift_2_1_power_downshift.csv"));
}

TEST(CampaignJob, StateValidationNamesTheKeyOfEachDamage) {
  const CampaignSettings s = tiny();
  const CampaignPoint& p = s.points[0];
  const PointOutcome good = hand_state(s, p);
  EXPECT_EQ(rejected_key(good, s, p), "(accepted)");
  // Each damage is named by its key; none of them may reach the maps or fronts.
  const auto damaged = [&](const std::function<void(PointOutcome&)>& edit) {
    PointOutcome o = good;
    edit(o);
    return rejected_key(o, s, p);
  };
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front[1].x.clear(); }), "front[1].x");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front[0].f.clear(); }), "front[0].f");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front[2].f = {1.0}; }), "front[2].f");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front[0].x[0] = -5.0; }), "front[0].x");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front[0].x[1] = 1e308; }), "front[0].x");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front[0].x[2] = 100.5; }), "front[0].x") << "off the 1 ms grid";
  EXPECT_EQ(damaged([](PointOutcome& o) { o.front.clear(); }), "front");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.picks[0].t1_ms = -5.0; }), "picks[0]");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.picks[2].t3_ms = 1e308; }), "picks[2]");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.pick_index[1] = 3; }), "pick_index[1]");
  EXPECT_EQ(damaged([](PointOutcome& o) { std::swap(o.pick_index[0], o.pick_index[2]); }), "pick_index[0]");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.generations = 2; }), "generations") << "max_generations is 1";
  EXPECT_EQ(damaged([](PointOutcome& o) { o.attempts = 3; }), "attempts") << "retries is 1";
  EXPECT_EQ(damaged([](PointOutcome& o) { o.ok = false; }), "ok");
  EXPECT_EQ(damaged([](PointOutcome& o) { o.point_id = "1-2_2500rpm"; }), "point");
  // A negative count is no count (it would read back as 2^64 - 1).
  std::string text = point_outcome_to_json(good);
  const std::size_t at = text.find("\"generations\": 1");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 16, "\"generations\": -1");
  try {
    (void)point_outcome_from_json(text);
    ADD_FAILURE() << "negative generations read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("generations: ", 0), 0U) << e.what();
  }
}

TEST(CampaignJob, DamagedStateIsReportedByFileAndKeyAndItsPointComputedAgain) {
  CampaignSettings s = tiny();
  s.optimizer.max_evaluations = s.optimizer.population;  // the smallest budget: one population
  const fs::path dir = fresh_dir("damaged");
  fs::create_directories(dir / "state");
  write_file_atomically(dir / "state/1-2_1500rpm.json", point_outcome_to_json(hand_state(s, s.points[0])));
  PointOutcome no_x = hand_state(s, s.points[1]);
  no_x.front[0].x.clear();  // well-formed JSON, no decision vector (the writer used to crash on it)
  const fs::path damaged = dir / "state/1-2_2500rpm.json";
  write_file_atomically(damaged, point_outcome_to_json(no_x));
  CountingRunner counter;
  std::vector<std::string> lines;
  LocalDistribution d(1);
  const CampaignReport r = run_campaign(
      s, options(dir), d, [&](const std::string& l) { lines.push_back(l); },
      [&](const CampaignSettings& a, const CampaignPoint& b) { return counter(a, b); });
  EXPECT_EQ(r.resumed, 1U);
  EXPECT_EQ(counter.calls.load(), 1) << "only the damaged point is computed again";
  ASSERT_TRUE(r.complete()) << r.summary;
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], damaged.string() +
                          ": front[0].x: has 0 values, (t1, t2, t3) expected (damaged state: the point is computed "
                          "again)");
  // Replaced by the new result, which validates.
  EXPECT_NO_THROW(validate_point_state(point_outcome_from_json(read_text(damaged)), s, s.points[1], "x"));
  EXPECT_TRUE(fs::exists(dir / "maps/shift_1_2_power_upshift.csv"));
  EXPECT_TRUE(amtcal::test::leftovers(dir).empty());
}

TEST(CampaignJob, AllPointsFailingLeavesThePreviousOutputsByteIdenticalAndExitsOne) {
  // A previous good output set (and resume state) in DIR.
  const fs::path dir = fresh_dir("all_fail");
  fs::create_directories(dir / "state");
  fs::create_directories(dir / "maps");
  fs::create_directories(dir / "fronts");
  write_file_atomically(dir / "maps/shift_2_1_power_downshift.csv", "previous map\n");
  write_file_atomically(dir / "maps.dcm", "previous dcm\n");
  write_file_atomically(dir / "fronts/2-1_6500rpm.csv", "previous front\n");
  write_file_atomically(dir / "summary.txt", "previous summary\n");
  write_file_atomically(dir / "config.toml", "# previous config\n");
  const auto before = amtcal::test::files_under(dir);
  // 2->1 from 6500 and 7000 1/min with 5 bar in the accumulator: no shift completes.
  const fs::path config = fresh_dir("all_fail.toml");
  write_file_atomically(config, R"([campaign]
name = "starved"
retries = 0
[[campaign.maps]]
shifts = ["2-1"]
kinds = ["power"]
shift_speed_rpm = [6500, 7000]
[optimizer]
population = 5
max_generations = 1
max_evaluations = 5
[bench]
accumulator_pressure_bar = 5
)");
  const amtcal::test::CliResult r =
      amtcal::test::run_calib_cli("campaign --threads 2 --config " + config.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("amtcal-calib: campaign: 2 of 2 operating points failed; the outputs in " + dir.string() +
                       " are as they were"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(amtcal::test::files_under(dir), before);
  EXPECT_TRUE(amtcal::test::leftovers(dir).empty());
}

TEST(CampaignJob, BadSettingOnTheCommandLineExitsTwoNamingFileLineAndKey) {
  const fs::path dir = fresh_dir("bad_setting");
  fs::create_directories(dir);
  write_file_atomically(dir / "summary.txt", "previous summary\n");
  const fs::path config = fresh_dir("bad_setting.toml");
  write_file_atomically(config, R"([campaign]
name = "odd"
[[campaign.maps]]
shifts = ["1-2"]
kinds = ["power"]
shift_speed_rpm = [1500, 2500]
[optimizer]
algorithm = "nsga2"
population = 7
)");
  const amtcal::test::CliResult r =
      amtcal::test::run_calib_cli("campaign --config " + config.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(config.string() +
                       ":9:14: optimizer.population: nsga2 cannot run with population 7 (nD = nC = population, nA = "
                       "population / 5): NSGA-II setting population must be even and >= 4"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(amtcal::test::files_under(dir),
            (std::map<std::string, std::string>{{"summary.txt", "previous summary\n"}}));
  EXPECT_TRUE(amtcal::test::leftovers(dir).empty());
}

TEST(OutputSet, ReplacesTheOwnedEntriesTogetherAndCarriesTheRest) {
  const fs::path dir = fresh_dir("output_set");
  fs::create_directories(dir / "maps");
  fs::create_directories(dir / "state");
  write_file_atomically(dir / "maps/old.csv", "old map\n");
  write_file_atomically(dir / "summary.txt", "old summary\n");
  write_file_atomically(dir / "state/a.json", "state\n");
  write_file_atomically(dir / "notes.txt", "the user's\n");
  const auto before = amtcal::test::files_under(dir);
  {
    // Not committed (a job that failed after writing part of its outputs): nothing changes.
    OutputSet set(dir, {"maps", "summary.txt", "maps.dcm"});
    EXPECT_TRUE(set.has_previous());
    set.write("maps/new.csv", "new map\n");
    EXPECT_THROW(set.write("state/b.json", "x"), std::logic_error) << "not an output of the job";
  }
  EXPECT_EQ(amtcal::test::files_under(dir), before);
  EXPECT_TRUE(amtcal::test::leftovers(dir).empty());
  OutputSet set(dir, {"maps", "summary.txt", "maps.dcm"});
  set.write("maps/new.csv", "new map\n");
  set.write("maps.dcm", "new dcm\n");
  set.commit();
  EXPECT_EQ(amtcal::test::files_under(dir), (std::map<std::string, std::string>{{"maps/new.csv", "new map\n"},
                                                                                {"maps.dcm", "new dcm\n"},
                                                                                {"notes.txt", "the user's\n"},
                                                                                {"state/a.json", "state\n"}}))
      << "owned entries absent from the new set (old.csv, summary.txt) are gone, the others carried over";
  EXPECT_TRUE(amtcal::test::leftovers(dir).empty());
  // Into a directory that does not exist yet.
  OutputSet fresh(dir / "sub" / "new", {"a.txt"});
  EXPECT_FALSE(fresh.has_previous());
  fresh.write("a.txt", "a\n");
  fresh.commit();
  EXPECT_EQ(read_text(dir / "sub/new/a.txt"), "a\n");
  EXPECT_TRUE(amtcal::test::leftovers(dir / "sub" / "new").empty());
}
