#include "amtcal/calib/problems/controller_tuning.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "amtcal/calib/sil/sil_trace_recorder.hpp"
#include "amtcal/calib/sil/tracking_comparison.hpp"

namespace amtcal::calib::opt {
namespace {

/// The decimal a float table entry was written as (0.1F -> 0.1), so eq. 3.18 sees the intended
/// eps and range, not their float rounding.
double decimal_of(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  double d = static_cast<double>(v);
  if (ec == std::errc()) std::from_chars(buf, end, d);
  return d;
}

const tcu::ActuatorParamRange& range_of(tcu::ActuatorParamId id) {
  return tcu::kActuatorParamRanges[static_cast<std::size_t>(id)];
}

constexpr std::size_t kRules = tcu::kFuzzyRuleCount;  // 49 per output

const char* const kSets[tcu::kFuzzyInputSets] = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};

class TuningEvaluator : public Evaluator {
 public:
  explicit TuningEvaluator(const ControllerTuningProblem& p) : problem_(p), benches_(p.make_benches()) {}

  Evaluation evaluate(const Vector& x) override {
    const TrackingScore s = score_tracking(benches_, problem_.calibration_for(x), problem_.spec());
    Evaluation e;
    if (s.plant_failed) {
      e.ok = false;
      e.failure = s.failure;
      return e;  // scored with worst_objectives() by the batch evaluator
    }
    e.objectives = {s.objective};
    return e;
  }

 private:
  const ControllerTuningProblem& problem_;
  TuningBenches benches_;
};

std::string shift_name(const SyncBenchSetup& b, const TuningCase& c) {
  return fmt::format("{}->{} {:g}/{:g}/{:g} ms", b.from_gear, b.to_gear, c.t1_ms, c.t2_ms, c.t3_ms);
}

}  // namespace

TunedParameter TunedParameter::from_table(const std::string& name) {
  for (const tcu::ActuatorParamRange& r : tcu::kActuatorParamRanges) {
    if (name == r.name) return TunedParameter{r.id, decimal_of(r.min), decimal_of(r.max), decimal_of(r.precision)};
  }
  throw std::invalid_argument("'" + name + "' is not a parameter of tcu::kActuatorParamRanges");
}

std::string TunedParameter::name() const { return range_of(id).name; }

TrackingScore score_tracking(TuningBenches& benches, const tcu::ActuatorCalibration& cal,
                             const ControllerTuningSpec& spec) {
  TrackingScore score;
  TraceRecorder recorder;
  double sum = 0.0, penalty = 0.0, effort_sum = 0.0;
  // One shift: false after a plant failure (then the score is a failure and nothing else counts).
  const auto judge = [&](SyncShiftBench& bench, const TuningCase& c, bool tracked) {
    SyncShiftRun run;
    run.t1_ms = c.t1_ms;
    run.t2_ms = c.t2_ms;
    run.t3_ms = c.t3_ms;
    run.noise = spec.noise;
    run.seed = spec.noise_seed;
    run.tail_ms = spec.tail_ms;
    // The objective's fixed window is the whole trajectory and tail; a check needs the engagement.
    run.stop_once_evaluated = !tracked;
    run.calibration = cal;
    const SyncShiftResult r = bench.run(run, recorder);
    if (r.error) {
      score.plant_failed = true;
      score.all_completed = false;
      score.failure = fmt::format("{}: {}", shift_name(bench.setup(), c), r.error->describe());
      return false;
    }
    if (tracked) {
      TrackingRow row;
      fixed_window_tracking(recorder.shift_trace(), row);  // eq. 3.20
      sum += row.e_nrms_pct / 100.0;
      effort_sum += r.current_target_variation_A_s();
    }
    const std::string why = r.failure(bench.setup().to_gear);
    const int extra_locks = std::abs(r.ring_locks() - 1);
    if (!why.empty()) {
      penalty += kIncompleteShiftPenalty;
      if (score.failure.empty()) score.failure = shift_name(bench.setup(), c) + ": " + why;
      score.all_completed = false;
    } else if (extra_locks > 0) {
      penalty += kRelockPenalty * static_cast<double>(extra_locks);
      score.extra_locks += extra_locks;
      if (score.failure.empty()) {
        score.failure = fmt::format("{}: {} locks on the ring", shift_name(bench.setup(), c), r.ring_locks());
      }
    }
    return true;
  };
  for (const TuningCase& c : spec.cases) {
    if (!judge(benches.cases, c, true)) return score;
  }
  for (SyncShiftBench& check : benches.checks) {
    if (!judge(check, spec.cases.front(), false)) return score;
  }
  const double n = static_cast<double>(spec.cases.size());
  score.e_nrms = sum / n;
  score.effort_A_s = effort_sum / n;
  score.objective = (sum + penalty) / n + spec.effort_weight_pct_per_A_s / 100.0 * score.effort_A_s;
  return score;
}

ControllerTuningProblem::ControllerTuningProblem(const plant::PlantParams& params, const SyncBenchSetup& setup,
                                                 ControllerTuningSpec spec)
    : params_(params), setup_(setup), spec_(std::move(spec)) {
  if (spec_.cases.empty()) throw std::invalid_argument("a tuning stage needs at least one trajectory case");
  if (!(spec_.effort_weight_pct_per_A_s >= 0.0 && std::isfinite(spec_.effort_weight_pct_per_A_s))) {
    throw std::invalid_argument("the valve-effort weight must be a finite number >= 0");
  }
  for (const TuningCase& c : spec_.cases) {
    for (double t : {c.t1_ms, c.t2_ms, c.t3_ms}) {
      if (!is_trajectory_duration(t)) throw std::invalid_argument(trajectory_duration_range_error());
    }
  }
  if (spec_.fuzzy_rules) {
    if (!spec_.parameters.empty()) throw std::invalid_argument("a stage tunes either parameters or the rule base");
    for (const char* out : {"dW", "dlambda"}) {
      for (std::size_t k = 0; k < kRules; ++k) {
        layout_.add(
            Gene::set_index(std::string(out) + "[" + kSets[k / 7] + "," + kSets[k % 7] + "]", tcu::kFuzzyOutputSets));
      }
    }
  } else {
    if (spec_.parameters.empty()) throw std::invalid_argument("a tuning stage needs at least one parameter");
    std::set<tcu::ActuatorParamId> seen;
    for (const TunedParameter& p : spec_.parameters) {
      if (!seen.insert(p.id).second) throw std::invalid_argument(p.name() + " is tuned twice");
      const TunedParameter table = TunedParameter::from_table(p.name());
      if (!(p.min >= table.min && p.max <= table.max && p.min < p.max)) {
        throw std::invalid_argument(p.name() + ": tuning range must lie inside the parameter's range");
      }
      layout_.add(Gene::real(p.name(), p.min, p.max, p.precision));
    }
  }
  pre_shift_ = SyncShiftBench(params_, setup_).pre_shift();
  for (const SyncBenchSetup& check : spec_.engagement_checks) {
    check_pre_shifts_.push_back(SyncShiftBench(params_, check).pre_shift());
  }
}

TuningBenches ControllerTuningProblem::make_benches() const {
  TuningBenches b{SyncShiftBench(params_, setup_, pre_shift_), {}};
  for (std::size_t i = 0; i < spec_.engagement_checks.size(); ++i) {
    b.checks.emplace_back(params_, spec_.engagement_checks[i], check_pre_shifts_[i]);
  }
  return b;
}

tcu::ActuatorCalibration ControllerTuningProblem::calibration_for(const Vector& x) const {
  if (x.size() != layout_.gene_count()) throw std::invalid_argument("decision vector has the wrong size");
  tcu::ActuatorCalibration cal = spec_.base;
  if (spec_.fuzzy_rules) {
    for (std::size_t k = 0; k < kRules; ++k) {
      const auto code = [&](double v) {
        return static_cast<std::uint8_t>(std::lround(std::fmin(std::fmax(v, 0.0), 7.0)));
      };
      cal.asmc.fuzzy.rules.dw_code[k / 7][k % 7] = code(x[k]);
      cal.asmc.fuzzy.rules.dlambda_code[k / 7][k % 7] = code(x[kRules + k]);
    }
    return cal;
  }
  for (std::size_t i = 0; i < spec_.parameters.size(); ++i) {
    *tcu::actuator_param_slot(cal, spec_.parameters[i].id) = static_cast<float>(x[i]);
  }
  return cal;
}

Vector ControllerTuningProblem::decision_of(const tcu::ActuatorCalibration& cal) const {
  Vector x;
  if (spec_.fuzzy_rules) {
    for (std::size_t k = 0; k < kRules; ++k) x.push_back(cal.asmc.fuzzy.rules.dw_code[k / 7][k % 7]);
    for (std::size_t k = 0; k < kRules; ++k) x.push_back(cal.asmc.fuzzy.rules.dlambda_code[k / 7][k % 7]);
    return x;
  }
  for (const TunedParameter& p : spec_.parameters) {
    const double v = static_cast<double>(*tcu::actuator_param_slot(cal, p.id));
    x.push_back(std::fmin(std::fmax(v, p.min), p.max));
  }
  return x;
}

std::unique_ptr<Evaluator> ControllerTuningProblem::make_evaluator() const {
  return std::make_unique<TuningEvaluator>(*this);
}

}  // namespace amtcal::calib::opt
