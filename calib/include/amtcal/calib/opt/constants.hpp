// Numbers the optimizers share, defined once: the optimizer library (amtcal::opt) sees neither
// tcu/ nor the rest of calib/, so it does not take calib's constants.hpp.
#ifndef AMTCAL_CALIB_OPT_CONSTANTS_HPP
#define AMTCAL_CALIB_OPT_CONSTANTS_HPP

namespace amtcal::calib::opt {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_CONSTANTS_HPP
