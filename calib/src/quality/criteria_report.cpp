#include "amtcal/calib/quality/criteria_report.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

namespace amtcal::calib {
namespace {

nlohmann::json number_or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

std::string text_or_dash(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
}

}  // namespace

std::string criteria_to_json(const ShiftCriteria& c) {
  nlohmann::json j;
  j["shift_ok"] = c.shift_ok;
  j["acceleration_source"] = acceleration_source_name(c.acceleration_source);
  if (!c.shift_ok) {
    j["failure"] = c.failure;
    return j.dump();
  }
  j["t1_ms"] = c.t1_ms;
  j["t2_ms"] = c.t2_ms;
  j["t3_ms"] = c.t3_ms;
  j["tsyn_ms"] = c.tsyn_ms;
  j["D_m_s3"] = c.D_m_s3;
  j["jpos_m_s3"] = c.jpos_m_s3;
  j["apos_m_s2"] = c.apos_m_s2;
  j["jneg_m_s3"] = c.jneg_m_s3;
  j["wear_J"] = number_or_null(c.wear_J);
  j["dw_at_engagement_rad_s"] = number_or_null(c.dw_at_engagement_rad_s);
  j["e_nrms_pct"] = number_or_null(c.e_nrms_pct);
  j["e_max_mm"] = number_or_null(c.e_max_mm);
  j["e_rms_mm"] = number_or_null(c.e_rms_mm);
  j["engine_speed_drop_rpm"] = number_or_null(c.engine_speed_drop_rpm);
  j["input_speed_drop_rpm"] = number_or_null(c.input_speed_drop_rpm);
  j["k_sign"] = c.k_sign;
  j["t_begin_s"] = c.t_begin_s;
  j["t_end_s"] = c.t_end_s;
  return j.dump();
}

std::string criteria_to_text(const ShiftCriteria& c) {
  if (!c.shift_ok) return "shift failed: " + c.failure + "\n";
  std::string s;
  s += fmt::format("{} from {:.4f} s to {:.4f} s\n", c.k_sign < 0 ? "upshift" : "downshift", c.t_begin_s, c.t_end_s);
  s += fmt::format("  t1 {:8.1f} ms   t2 {:8.1f} ms   t3 {:8.1f} ms   tsyn {:8.1f} ms\n", c.t1_ms, c.t2_ms, c.t3_ms,
                   c.tsyn_ms);
  s += fmt::format("  D    {:10.4f} m/s^3   (discomfort, eq. 4.5; acceleration from {})\n", c.D_m_s3,
                   c.acceleration_source == AccelerationSource::OutputSpeed ? "the output shaft speed" : "the seat");
  s += fmt::format("  apos {:10.4f} m/s^2   jpos {:10.4f} m/s^3   jneg {:10.4f} m/s^3\n", c.apos_m_s2, c.jpos_m_s3,
                   c.jneg_m_s3);
  s += "  wear " + text_or_dash(c.wear_J, "{:10.4f}") + " J   (eq. 4.12)   delta omega at dog contact " +
       text_or_dash(c.dw_at_engagement_rad_s, "{:.3f}") + " rad/s\n";
  s += "  e_NRMS " + text_or_dash(c.e_nrms_pct, "{:.3f}") + " %   e_max " + text_or_dash(c.e_max_mm, "{:.3f}") +
       " mm   e_RMS " + text_or_dash(c.e_rms_mm, "{:.3f}") + " mm\n";
  s += "  engine speed drop " + text_or_dash(c.engine_speed_drop_rpm, "{:.1f}") + " 1/min   input speed drop " +
       text_or_dash(c.input_speed_drop_rpm, "{:.1f}") + " 1/min\n";
  return s;
}

}  // namespace amtcal::calib
