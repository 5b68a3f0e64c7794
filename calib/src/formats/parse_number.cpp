#include "amtcal/calib/formats/parse_number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace amtcal::calib {

std::variant<double, std::string> parse_finite_double(std::string_view text) {
  if (text.empty()) return std::string("empty field, a number is required");
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) return "'" + std::string(text) + "' is out of the range of a double";
  if (ec != std::errc() || end == digits.data()) return "'" + std::string(text) + "' is not a number";
  if (end != digits.data() + digits.size()) {
    return "trailing characters '" + std::string(end, digits.data() + digits.size()) + "' after " +
           std::string(digits.data(), end);
  }
  if (!std::isfinite(value)) return "'" + std::string(text) + "' is not a finite number";
  return value;
}

std::string format_double_exact(double value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  return (ec == std::errc()) ? std::string(buf, end) : std::string("nan");
}

}  // namespace amtcal::calib
