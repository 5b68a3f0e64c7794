// Numbers calib shares, defined once.
#ifndef AMTCAL_CALIB_CONSTANTS_HPP
#define AMTCAL_CALIB_CONSTANTS_HPP

#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal::calib {

inline constexpr double kPi = 3.14159265358979323846;

/// The SiL step: the TCU's tcu::kStepTime_s, as the double 1e-3 (static_cast<double>(0.001F) is
/// 1.0000000475e-3: plant steps and trace times would drift from whole milliseconds).
inline constexpr double kStep_s = 1e-3;
static_assert(static_cast<float>(kStep_s) == tcu::kStepTime_s, "the SiL steps with the TCU");

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_CONSTANTS_HPP
