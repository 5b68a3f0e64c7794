// Synthetic shift traces with analytic answers for the evaluator tests. The shapes are
// chosen so every criterion has a closed form (see each field's comment).
#ifndef AMTCAL_TESTS_CALIB_SHIFT_TRACE_BUILDER_HPP
#define AMTCAL_TESTS_CALIB_SHIFT_TRACE_BUILDER_HPP

#include <cmath>

#include "amtcal/calib/quality/shift_quality.hpp"

namespace amtcal::test {

constexpr double kPi = 3.14159265358979323846;

struct SyntheticShift {
  double dt_s = 1e-4;
  double t_request_s = 0.1;  // TCU requests synchronization; sleeve starts moving
  double ramp1_s = 0.08;     // neutral 20 mm -> 23.2 mm (crosses sync 23 mm at 3/3.2 of it)
  double sync_s = 0.12;      // delta omega: linear from dw0 to 0 over this time
  double ramp3_s = 0.09;     // 23.2 mm -> 27.2 mm (crosses end - tolerance = 26.8 mm at 0.9 of it)
  double dw0_rad_s = -40.0;  // negative: upshift (K = -1)
  double friction_torque_Nm = 20.0;
  double a0_m_s2 = 0.0;      // constant acceleration everywhere
  double burst2_m_s2 = 0.0;  // + A sin^2 burst over the detected t2 (sign follows -K)
  double burst3_m_s2 = 0.0;  // - B sin^2 burst over the detected t3 (sign follows +K)
  double ref_offset_mm = 0.05;
  double settle_s = 0.05;

  // Phase instants as the evaluator must find them (settings: tolerance 0.2 mm, 1 rad/s).
  double t2_begin() const { return t_request_s + ramp1_s * (3.0 / 3.2); }
  double hold_end() const { return t_request_s + ramp1_s + sync_s; }  // sleeve leaves 23.2 mm
  double dw_start() const { return t2_begin(); }
  double t3_begin() const { return dw_start() + sync_s * (1.0 - 1.0 / std::abs(dw0_rad_s)); }
  double t_end() const { return hold_end() + ramp3_s * 0.9; }
  double k() const { return dw0_rad_s < 0.0 ? -1.0 : 1.0; }

  double position_mm(double t) const {
    if (t <= t_request_s) return 20.0;
    if (t <= t_request_s + ramp1_s) return 20.0 + 3.2 * (t - t_request_s) / ramp1_s;
    if (t <= hold_end()) return 23.2;
    if (t <= hold_end() + ramp3_s) return 23.2 + 4.0 * (t - hold_end()) / ramp3_s;
    return 27.2;
  }
  double dw_rad_s(double t) const {
    if (t <= dw_start()) return dw0_rad_s;
    if (t <= dw_start() + sync_s) return dw0_rad_s * (1.0 - (t - dw_start()) / sync_s);
    return 0.0;
  }
  double accel_m_s2(double t) const {
    double a = a0_m_s2;
    const double l2 = t3_begin() - t2_begin(), l3 = t_end() - t3_begin();
    if (t > t2_begin() && t < t3_begin()) a += -k() * burst2_m_s2 * std::pow(std::sin(kPi * (t - t2_begin()) / l2), 2);
    if (t > t3_begin() && t < t_end()) a += k() * burst3_m_s2 * std::pow(std::sin(kPi * (t - t3_begin()) / l3), 2);
    return a;
  }

  calib::ShiftTrace build() const {
    calib::ShiftTrace tr;
    const double t_stop = t_end() + settle_s;
    for (long i = 0;; ++i) {
      const double t = static_cast<double>(i) * dt_s;
      if (t > t_stop) break;
      tr.time_s.push_back(t);
      tr.gear_position_mm.push_back(position_mm(t));
      tr.gear_position_ref_mm.push_back(position_mm(t) + ref_offset_mm);
      tr.sync_speed_difference_rad_s.push_back(dw_rad_s(t));
      tr.seat_accel_m_s2.push_back(accel_m_s2(t));
      tr.sync_friction_torque_Nm.push_back((t >= t2_begin() && t <= dw_start() + sync_s) ? friction_torque_Nm : 0.0);
      tr.engine_speed_rpm.push_back(1660.0 - 700.0 * std::min(1.0, std::max(0.0, (t - t_request_s) / 0.3)));
      tr.input_shaft_speed_rpm.push_back(1660.0 - 720.0 * std::min(1.0, std::max(0.0, (t - t_request_s) / 0.3)));
      tr.sync_request.push_back(t >= t_request_s ? 1.0 : 0.0);
    }
    return tr;
  }

  static calib::EvaluationSettings settings() {
    calib::EvaluationSettings s;
    s.neutral_position_mm = 20.0;
    s.sync_position_mm = 23.0;
    s.end_position_mm = 27.0;
    s.leave_neutral_tolerance_mm = 0.2;
    s.end_tolerance_mm = 0.2;
    s.synchronized_speed_rad_s = 1.0;
    return s;
  }
};

}  // namespace amtcal::test

#endif
