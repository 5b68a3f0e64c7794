#include "amtcal/calib/quality/shift_quality.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "amtcal/calib/quality/output_speed_acceleration.hpp"
#include "amtcal/calib/quality/time_derivative.hpp"

namespace amtcal::calib {
namespace {

// Linear interpolation of a sampled column at time t (t inside the trace).
double sample_at(const std::vector<double>& t, const std::vector<double>& v, double at) {
  const auto it = std::lower_bound(t.begin(), t.end(), at);
  if (it == t.begin()) return v.front();
  if (it == t.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double f = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + f * (v[i] - v[i - 1]);
}

// First instant at or after t_from where g(i) >= 0, interpolated between samples.
std::optional<double> first_crossing(const std::vector<double>& t, double t_from,
                                     const std::function<double(std::size_t)>& g) {
  const std::size_t n = t.size();
  std::size_t i = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_from) - t.begin());
  if (i >= n) return std::nullopt;
  if (g(i) >= 0.0) {
    if (i == 0 || t[i] == t_from) return t[i];
    // The crossing may lie between t_from and t[i]; t_from itself is where we start looking.
    const double g_prev = g(i - 1);
    if (g_prev >= 0.0) return t_from;
    const double f = -g_prev / (g(i) - g_prev);
    return std::max(t_from, t[i - 1] + f * (t[i] - t[i - 1]));
  }
  for (++i; i < n; ++i) {
    const double gi = g(i);
    if (gi >= 0.0) {
      const double gp = g(i - 1);
      const double f = -gp / (gi - gp);
      return t[i - 1] + f * (t[i] - t[i - 1]);
    }
  }
  return std::nullopt;
}

// Integral of a sampled function over [a, b], trapezoidal on the piecewise-linear interpolant.
double integrate(const std::vector<double>& t, const std::vector<double>& f, double a, double b) {
  if (b <= a) return 0.0;
  double sum = 0.0;
  double t_prev = a;
  double f_prev = sample_at(t, f, a);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= a) continue;
    if (t[i] >= b) break;
    sum += 0.5 * (f_prev + f[i]) * (t[i] - t_prev);
    t_prev = t[i];
    f_prev = f[i];
  }
  sum += 0.5 * (f_prev + sample_at(t, f, b)) * (b - t_prev);
  return sum;
}

// Index range of the samples with a <= t <= b (may be empty: first > last).
struct Window {
  std::size_t first, last;
  bool empty() const { return first > last; }
};
Window samples_in(const std::vector<double>& t, double a, double b) {
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), a) - t.begin());
  const std::size_t end = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), b) - t.begin());
  if (end == 0 || first >= end) return {1, 0};
  return {first, end - 1};
}

// Index in w maximizing score(i); w must not be empty.
std::size_t arg_max(Window w, const std::function<double(std::size_t)>& score) {
  std::size_t best = w.first;
  for (std::size_t i = w.first + 1; i <= w.last; ++i) {
    if (score(i) > score(best)) best = i;
  }
  return best;
}

void check_column(const std::vector<double>& c, std::size_t n, const char* name, bool optional) {
  if (optional && c.empty()) return;
  if (c.size() != n) {
    throw std::invalid_argument(std::string("trace column ") + name + " has " + std::to_string(c.size()) +
                                " samples, time_s has " + std::to_string(n));
  }
}

void validate(const ShiftTrace& tr, const EvaluationSettings& s) {
  const std::size_t n = tr.size();
  if (n < 3) throw std::invalid_argument("trace has fewer than 3 samples");
  for (const ShiftTraceColumn& col : kShiftTraceColumns) check_column(tr.*col.member, n, col.name, !col.required);
  if (s.acceleration_source == AccelerationSource::Seat && tr.seat_accel_m_s2.empty()) {
    throw std::invalid_argument("trace column seat_accel_m_s2 is missing (needed by the seat acceleration source)");
  }
  if (s.acceleration_source == AccelerationSource::OutputSpeed) {
    if (tr.output_shaft_speed_rpm.empty()) {
      throw std::invalid_argument(
          "trace column output_shaft_speed_rpm is missing (needed by the output-speed acceleration source)");
    }
    if (!s.output_speed_to_road_m_rad) {
      throw std::invalid_argument(
          "output_speed_to_road_m_rad (r_wheel / i_final, m/rad) is not set (needed by the output-speed acceleration "
          "source)");
    }
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(tr.time_s[i] > tr.time_s[i - 1])) {
      throw std::invalid_argument("time_s is not strictly increasing at sample " + std::to_string(i));
    }
  }
}

/// a(t) of the chosen source: the seat column itself, or derived from the output shaft speed into out.
const std::vector<double>& acceleration(const ShiftTrace& tr, const EvaluationSettings& s, std::vector<double>& out) {
  if (s.acceleration_source == AccelerationSource::Seat) return tr.seat_accel_m_s2;
  out = output_speed_acceleration_m_s2(tr.time_s, tr.output_shaft_speed_rpm, *s.output_speed_to_road_m_rad);
  return out;
}

ShiftCriteria failed(ShiftCriteria c, std::string why) {
  c.shift_ok = false;
  c.failure = std::move(why);
  return c;
}

double speed_drop(const std::vector<double>& t, const std::vector<double>& n, double a, double b) {
  double lowest = sample_at(t, n, b);
  const Window w = samples_in(t, a, b);
  for (std::size_t i = w.first; !w.empty() && i <= w.last; ++i) lowest = std::min(lowest, n[i]);
  return sample_at(t, n, a) - lowest;
}

}  // namespace

const char* acceleration_source_name(AccelerationSource s) {
  return s == AccelerationSource::OutputSpeed ? "output_speed" : "seat";
}

std::optional<AccelerationSource> acceleration_source_from_name(std::string_view name) {
  if (name == "seat") return AccelerationSource::Seat;
  if (name == "output_speed" || name == "output-speed") return AccelerationSource::OutputSpeed;
  return std::nullopt;
}

ShiftCriteria evaluate_shift(const ShiftTrace& tr, const EvaluationSettings& s) {
  if (s.evaluate_from_s) {
    const std::vector<double>& t = tr.time_s;
    const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), *s.evaluate_from_s) - t.begin());
    if (first == t.size()) {
      ShiftCriteria c;
      c.acceleration_source = s.acceleration_source;
      return failed(c, "no sample at or after evaluate_from_s");
    }
    EvaluationSettings from_there = s;
    from_there.evaluate_from_s.reset();
    return evaluate_shift(shift_trace_from(tr, first), from_there);
  }
  validate(tr, s);
  const std::vector<double>& t = tr.time_s;
  std::vector<double> derived;
  const std::vector<double>& a = acceleration(tr, s, derived);
  ShiftCriteria c;
  c.acceleration_source = s.acceleration_source;

  // Progress towards the target side, 0 at neutral.
  const double dir = (s.end_position_mm >= s.neutral_position_mm) ? 1.0 : -1.0;
  const auto progress = [&](std::size_t i) { return dir * (tr.gear_position_mm[i] - s.neutral_position_mm); };
  const double sync_progress = dir * (s.sync_position_mm - s.neutral_position_mm);
  const double end_progress = dir * (s.end_position_mm - s.neutral_position_mm) - s.end_tolerance_mm;
  if (!(sync_progress > s.leave_neutral_tolerance_mm) || !(end_progress > sync_progress)) {
    return failed(c, "positions must be ordered neutral < sync < end along the shift direction");
  }

  // t_begin: the TCU's synchronization request if recorded (eq. 4.11), else leaving neutral.
  std::optional<double> t_begin;
  if (!tr.sync_request.empty()) {
    // A logged flag is a step: the first sample that shows it is the instant (no interpolation).
    const auto on = std::find_if(tr.sync_request.begin(), tr.sync_request.end(), [](double r) { return r >= 0.5; });
    if (on != tr.sync_request.end()) t_begin = t[static_cast<std::size_t>(on - tr.sync_request.begin())];
  } else {
    t_begin = first_crossing(t, t.front(), [&](std::size_t i) { return progress(i) - s.leave_neutral_tolerance_mm; });
  }
  if (!t_begin) return failed(c, "the sleeve never leaves neutral");
  const auto t2_begin = first_crossing(t, *t_begin, [&](std::size_t i) { return progress(i) - sync_progress; });
  if (!t2_begin) return failed(c, "the sleeve never reaches the synchronization position");
  const auto t3_begin = first_crossing(t, *t2_begin, [&](std::size_t i) {
    return s.synchronized_speed_rad_s - std::abs(tr.sync_speed_difference_rad_s[i]);
  });
  if (!t3_begin) return failed(c, "the speed difference is never synchronized");
  const auto t_end = first_crossing(t, *t3_begin, [&](std::size_t i) { return progress(i) - end_progress; });
  if (!t_end) return failed(c, "the sleeve never reaches the end position");

  c.t_begin_s = *t_begin;
  c.t2_begin_s = *t2_begin;
  c.t3_begin_s = *t3_begin;
  c.t_end_s = *t_end;
  c.t1_ms = 1e3 * (c.t2_begin_s - c.t_begin_s);
  c.t2_ms = 1e3 * (c.t3_begin_s - c.t2_begin_s);
  c.t3_ms = 1e3 * (c.t_end_s - c.t3_begin_s);
  c.tsyn_ms = 1e3 * (c.t_end_s - c.t_begin_s);  // eq. 4.11
  const double tsyn_s = c.t_end_s - c.t_begin_s;

  if (s.k_sign) {
    c.k_sign = (*s.k_sign < 0) ? -1 : 1;
  } else {
    const double dw = sample_at(t, tr.sync_speed_difference_rad_s, c.t2_begin_s);
    if (dw == 0.0) return failed(c, "cannot tell up- from downshift: delta omega is zero when t2 begins");
    c.k_sign = (dw < 0.0) ? -1 : 1;
  }

  // eq. 4.5: D = (1/tsyn) * ((1/tsyn) * integral a^4 dt)^(1/4).
  std::vector<double> a4(tr.size());
  std::transform(a.begin(), a.end(), a4.begin(), [](double x) { return x * x * x * x; });
  c.D_m_s3 = std::pow(integrate(t, a4, c.t_begin_s, c.t_end_s) / tsyn_s, 0.25) / tsyn_s;

  // apos/jpos in t2, jneg in t3 (eq. 4.6-4.10). The friction torque pushes the acceleration in
  // the direction -K (eq. 4.4), engagement in t3 in the direction +K.
  const std::vector<double> jerk = time_derivative(t, a);
  const double towards_peak = -static_cast<double>(c.k_sign);
  const Window w2 = samples_in(t, c.t2_begin_s, c.t3_begin_s);
  if (!w2.empty()) {
    const std::size_t peak = arg_max(w2, [&](std::size_t i) { return towards_peak * a[i]; });
    c.apos_m_s2 = a[peak];
    const std::size_t rise = arg_max({w2.first, peak}, [&](std::size_t i) { return towards_peak * jerk[i]; });
    c.jpos_m_s3 = jerk[rise];
  } else {
    c.apos_m_s2 = sample_at(t, a, c.t2_begin_s);
    c.jpos_m_s3 = sample_at(t, jerk, c.t2_begin_s);
  }
  const Window w3 = samples_in(t, c.t3_begin_s, c.t_end_s);
  if (!w3.empty()) {
    c.jneg_m_s3 = jerk[arg_max(w3, [&](std::size_t i) { return -towards_peak * jerk[i]; })];
  } else {
    c.jneg_m_s3 = sample_at(t, jerk, c.t3_begin_s);
  }

  // eq. 4.12 over t2.
  if (!tr.sync_friction_torque_Nm.empty()) {
    std::vector<double> power(tr.size());
    for (std::size_t i = 0; i < tr.size(); ++i) {
      power[i] = std::abs(tr.sync_friction_torque_Nm[i] * tr.sync_speed_difference_rad_s[i]);
    }
    c.wear_J = integrate(t, power, c.t2_begin_s, c.t3_begin_s);
  }

  // eq. 3.20 over the shift window: error normalized by the reference's range.
  if (!tr.gear_position_ref_mm.empty()) {
    const Window w = samples_in(t, c.t_begin_s, c.t_end_s);
    if (!w.empty()) {
      double ref_min = tr.gear_position_ref_mm[w.first], ref_max = ref_min, sq = 0.0, e_max = 0.0;
      for (std::size_t i = w.first; i <= w.last; ++i) {
        ref_min = std::min(ref_min, tr.gear_position_ref_mm[i]);
        ref_max = std::max(ref_max, tr.gear_position_ref_mm[i]);
        const double e = tr.gear_position_ref_mm[i] - tr.gear_position_mm[i];
        sq += e * e;
        e_max = std::max(e_max, std::abs(e));
      }
      const double count = static_cast<double>(w.last - w.first + 1);
      c.e_rms_mm = std::sqrt(sq / count);
      c.e_max_mm = e_max;
      if (ref_max > ref_min) c.e_nrms_pct = 100.0 * *c.e_rms_mm / (ref_max - ref_min);
    }
  }

  if (!tr.engine_speed_rpm.empty())
    c.engine_speed_drop_rpm = speed_drop(t, tr.engine_speed_rpm, c.t_begin_s, c.t_end_s);
  if (!tr.input_shaft_speed_rpm.empty()) {
    c.input_speed_drop_rpm = speed_drop(t, tr.input_shaft_speed_rpm, c.t_begin_s, c.t_end_s);
  }

  // The dogs meet where the sleeve first reaches the dog contact after the ring; the speed
  // difference they meet with is the last sample before (the engaged gear then forces it to zero).
  if (s.dog_contact_position_mm) {
    const double dog_progress = dir * (*s.dog_contact_position_mm - s.neutral_position_mm);
    const Window w = samples_in(t, c.t2_begin_s, c.t_end_s);
    for (std::size_t i = w.first; !w.empty() && i <= w.last; ++i) {
      if (progress(i) >= dog_progress) {
        c.dw_at_engagement_rad_s = tr.sync_speed_difference_rad_s[i > 0 ? i - 1 : 0];
        break;
      }
    }
    if (!c.dw_at_engagement_rad_s) return failed(c, "the sleeve never reaches the dog contact position before t_end");
    if (std::abs(*c.dw_at_engagement_rad_s) > s.max_dw_at_engagement_rad_s) {
      return failed(c, fmt::format("the dogs meet with a speed difference of {:.2f} rad/s, more than the {:g} rad/s "
                                   "allowed (max_dw_at_engagement_rad_s)",
                                   *c.dw_at_engagement_rad_s, s.max_dw_at_engagement_rad_s));
    }
  }

  c.shift_ok = true;
  return c;
}

}  // namespace amtcal::calib
