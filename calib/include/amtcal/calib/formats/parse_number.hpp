// Strict text -> number conversion for every host-side reader (traces, configs, maps):
// the whole field must be one finite decimal number. "12ms", "0x10", "1e", "nan", "inf" and
// "" are errors, not silently truncated values.
#ifndef AMTCAL_CALIB_PARSE_NUMBER_HPP
#define AMTCAL_CALIB_PARSE_NUMBER_HPP

#include <string>
#include <string_view>
#include <variant>

namespace amtcal::calib {

/// The value, or the reason it is not one (e.g. "trailing characters 'ms' after 12").
std::variant<double, std::string> parse_finite_double(std::string_view text);

/// Shortest decimal text that reads back to exactly the same double.
std::string format_double_exact(double value);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_PARSE_NUMBER_HPP
