// Numbers in the optimizers' error messages: the shortest decimal text that reads back to the
// same double, as formats/parse_number.hpp's format_double_exact (opt does not link the formats).
#ifndef AMTCAL_CALIB_OPT_NUMBER_TEXT_HPP
#define AMTCAL_CALIB_OPT_NUMBER_TEXT_HPP

#include <charconv>
#include <string>
#include <system_error>

namespace amtcal::calib::opt {

inline std::string format_double_exact(double value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  return (ec == std::errc()) ? std::string(buf, end) : std::string("nan");
}

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_NUMBER_TEXT_HPP
