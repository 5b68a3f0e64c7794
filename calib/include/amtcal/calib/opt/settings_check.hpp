// One way of rejecting a bad setting: an std::invalid_argument naming the algorithm, the
// setting and its allowed range.
#ifndef AMTCAL_CALIB_OPT_SETTINGS_CHECK_HPP
#define AMTCAL_CALIB_OPT_SETTINGS_CHECK_HPP

#include <stdexcept>
#include <string>

namespace amtcal::calib::opt {

inline void require_setting(bool ok, const std::string& algorithm, const std::string& setting,
                            const std::string& allowed) {
  if (!ok) throw std::invalid_argument(algorithm + " setting " + setting + " must be " + allowed);
}

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_SETTINGS_CHECK_HPP
