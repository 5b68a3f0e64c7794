#include "amtcal/calib/jobs/campaign_config.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/calib/formats/fnv1a.hpp"
#include "amtcal/calib/formats/map_csv.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/opt/moo_algorithms.hpp"
#include "amtcal/calib/sil/setting_ranges.hpp"

namespace amtcal::calib::jobs {
namespace {

std::vector<std::string> shift_names() {
  std::vector<std::string> v{"all-upshifts", "all-downshifts"};
  for (int a = 1; a <= 5; ++a) {
    for (int b = 1; b <= 5; ++b) {
      if (a != b) v.push_back(std::to_string(a) + "-" + std::to_string(b));
    }
  }
  return v;
}

/// "1-2" -> (1, 2); the groups expand to the neighbouring-gear shifts.
std::vector<std::pair<int, int>> expand_shift(const std::string& s) {
  std::vector<std::pair<int, int>> out;
  if (s == "all-upshifts") {
    for (int g = 1; g <= 4; ++g) out.emplace_back(g, g + 1);
  } else if (s == "all-downshifts") {
    for (int g = 5; g >= 2; --g) out.emplace_back(g, g - 1);
  } else {
    out.emplace_back(s[0] - '0', s[2] - '0');
  }
  return out;
}

tcu::ShiftKind kind_of(const std::string& kind, bool upshift) {
  if (kind == "power") return upshift ? tcu::ShiftKind::PowerUpshift : tcu::ShiftKind::PowerDownshift;
  return upshift ? tcu::ShiftKind::OverrunUpshift : tcu::ShiftKind::OverrunDownshift;
}

/// splitmix64 finalizer: a well-mixed 64-bit function of its input.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::string CampaignMap::name() const {
  return "shift_" + std::to_string(from_gear) + "_" + std::to_string(to_gear) + "_" + shift_kind_name(kind);
}

std::string CampaignPoint::id() const {
  return std::to_string(from_gear) + "-" + std::to_string(to_gear) + "_" + format_double_exact(shift_speed_rpm) + "rpm";
}

SyncBenchSetup CampaignSettings::bench_for(const CampaignPoint& p) const {
  SyncBenchSetup s = bench;
  s.from_gear = p.from_gear;
  s.to_gear = p.to_gear;
  s.input_shaft_speed_rpm = p.shift_speed_rpm;
  return s;
}

std::uint64_t CampaignSettings::point_seed(const CampaignPoint& p, int attempt) const {
  return mix(mix(seed ^ fnv1a(p.id())) + static_cast<std::uint64_t>(attempt));
}

std::string CampaignSettings::fingerprint(const CampaignPoint& p) const {
  const SyncBenchSetup b = bench_for(p);
  const CampaignOptimizer& o = optimizer;
  return "point=" + p.id() + ";seed=" + std::to_string(seed) + ";retries=" + std::to_string(retries) +
         ";algorithm=" + o.algorithm + ";population=" + std::to_string(o.population) +
         ";max_generations=" + std::to_string(o.max_generations) +
         ";max_evaluations=" + std::to_string(o.max_evaluations) +
         ";coverage=" + std::to_string(o.coverage_successive) + "/" + format_double_exact(o.coverage_threshold) +
         ";decision_step_ms=" + format_double_exact(o.decision_step_ms) + ";mutation=" + o.mutation +
         ";accumulator_pressure_bar=" + format_double_exact(b.accumulator_pressure_bar) +
         ";battery_voltage_V=" + format_double_exact(b.battery_voltage_V) +
         ";settle_ms=" + std::to_string(b.settle_ms) + ";output_speed_held=" + (b.output_speed_held ? "1" : "0") +
         ";road_grade_rad=" + format_double_exact(b.road_grade_rad) + ";controller=" + controller_name(run.controller) +
         ";tail_ms=" + std::to_string(run.tail_ms) + ";noise=" + (run.noise ? "1" : "0");
}

std::size_t CampaignSettings::point_index(const CampaignPoint& p) const {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i] == p) return i;
  }
  return points.size();
}

CampaignSettings read_campaign_settings(ConfigFile& config) {
  ConfigTable& root = config.root();
  CampaignSettings s;
  ConfigTable c = root.table("campaign");
  s.name = c.string("name");
  // The name is quoted in the DCM's LANGNAME strings, which have no escapes, and written as a
  // metadata line of every map and front.
  const bool printable = std::all_of(s.name.begin(), s.name.end(),
                                     [](char ch) { return ch >= ' ' && ch <= '~' && ch != '"' && ch != '\\'; });
  if (s.name.empty() || !printable) c.fail("name", "one non-empty line of printable ASCII without '\"' or '\\'");
  s.seed = static_cast<std::uint64_t>(c.integer_or("seed", 1, 0, INT64_MAX));
  s.threads = static_cast<unsigned>(c.integer_or("threads", 0, 0, 256));
  s.retries = static_cast<int>(c.integer_or("retries", 1, 0, 10));
  for (ConfigTable& m : c.tables("maps")) {
    const std::vector<std::string> shifts = m.strings("shifts", shift_names(), 1, 20);
    const std::vector<std::string> kinds = m.strings("kinds", {"power", "overrun"}, 1, 2);
    const std::vector<double> speeds = m.numbers("shift_speed_rpm", kInputShaftSpeedRange_rpm, 2, 16);
    for (std::size_t i = 1; i < speeds.size(); ++i) {
      if (!(speeds[i] > speeds[i - 1])) m.fail("shift_speed_rpm", "breakpoints must increase strictly");
    }
    for (const std::string& shift : shifts) {
      for (const auto& [from, to] : expand_shift(shift)) {
        for (const std::string& kind : kinds) {
          CampaignMap map{from, to, kind_of(kind, to > from), speeds};
          for (const CampaignMap& other : s.maps) {
            if (other.name() == map.name())
              m.fail("shifts", map.name() + " is listed twice (one map per gear pair and kind)");
          }
          s.maps.push_back(map);
          for (double n : speeds) {
            const CampaignPoint p{from, to, n};
            if (s.point_index(p) == s.points.size()) s.points.push_back(p);
          }
        }
      }
    }
    m.finish();
  }
  if (s.maps.empty()) c.fail("maps", "at least one [[campaign.maps]] table is required");
  c.finish();

  if (auto t = root.optional_table("optimizer")) {
    CampaignOptimizer& o = s.optimizer;
    o.algorithm = t->string_or("algorithm", o.algorithm, opt::algorithm_keys());
    o.population = static_cast<std::size_t>(t->integer_or("population", static_cast<std::int64_t>(o.population),
                                                          opt::kMinMooPopulation, opt::kMaxMooPopulation));
    o.max_generations = static_cast<std::size_t>(t->integer_or("max_generations", 5, 0, opt::kMaxMooGenerations));
    o.max_evaluations = static_cast<std::uint64_t>(t->integer_or("max_evaluations", 0, 0, opt::kMaxMooEvaluations));
    o.coverage_successive =
        static_cast<std::size_t>(t->integer_or("coverage_successive", 0, 0, opt::kMaxCoverageSuccessive));
    o.coverage_threshold = t->number_or("coverage_threshold", 0.96, Range{0.0, 1.0});
    o.decision_step_ms = t->number_or("decision_step_ms", 1.0, Range{0.0, opt::kMaxDecisionStep_ms});
    o.mutation = t->string_or("mutation", o.mutation, opt::mutation_preset_keys());
    const std::string why = opt::moo_settings_error(opt::parse_algorithm(o.algorithm), o.population,
                                                    opt::parse_mutation_preset(o.mutation));
    if (!why.empty()) t->fail("population", why);
    if (o.max_generations == 0 && o.max_evaluations == 0) {
      t->fail("max_generations", "set max_generations and/or max_evaluations (both 0 means the run never ends)");
    }
    t->finish();
  }
  if (auto t = root.optional_table("bench")) {
    SyncBenchSetup& b = s.bench;
    b.accumulator_pressure_bar =
        t->number_or("accumulator_pressure_bar", b.accumulator_pressure_bar, kAccumulatorPressureRange_bar);
    b.battery_voltage_V = t->number_or("battery_voltage_V", b.battery_voltage_V, kBatteryVoltageRange_V);
    b.settle_ms = static_cast<int>(t->integer_or("settle_ms", b.settle_ms, kSettleRange_ms.min, kSettleRange_ms.max));
    b.output_speed_held = t->boolean_or("output_speed_held", b.output_speed_held);
    // Grade in percent (rise per run, as road signs give it) -> angle.
    b.road_grade_rad = std::atan(t->number_or("road_grade_pct", 0.0, Range{-30.0, 30.0}) / 100.0);
    t->finish();
  }
  if (auto t = root.optional_table("shift")) {
    std::vector<std::string> names;
    for (SyncController ctl : all_controllers()) names.emplace_back(controller_name(ctl));
    s.run.controller = *controller_from_name(t->string_or("controller", "asmc", names));
    s.run.tail_ms = static_cast<int>(t->integer_or("tail_ms", s.run.tail_ms, kTailRange_ms.min, kTailRange_ms.max));
    t->finish();
  }
  root.finish();
  return s;
}

}  // namespace amtcal::calib::jobs
