// The allowed values of the SiL bench's and shift run's settings: one declaration for every
// reader of them (campaign, optimize and compare jobs, tune job, scenario files), so the same
// quantity is accepted in the same range wherever it is configured.
#ifndef AMTCAL_CALIB_SIL_SETTING_RANGES_HPP
#define AMTCAL_CALIB_SIL_SETTING_RANGES_HPP

#include <cstdint>

#include "amtcal/calib/formats/config.hpp"

namespace amtcal::calib {

/// n1 at the shift's start (also the maps' shift_speed_rpm axis).
inline constexpr Range kInputShaftSpeedRange_rpm{100.0, 7000.0};
/// Accumulator pressure of the bench: nearly empty (5 bar) to above the pump's switch-off
/// pressure (51.2 bar, plant/hydraulic_supply.hpp).
inline constexpr Range kAccumulatorPressureRange_bar{5.0, 60.0};
/// Supply of the actuator's H-bridge (vehicle electrical system).
inline constexpr Range kBatteryVoltageRange_V{6.0, 16.0};

struct IntegerRange {
  std::int64_t min;
  std::int64_t max;
};

/// Neutral hold before the bench's pre-shift snapshot.
inline constexpr IntegerRange kSettleRange_ms{1, 5000};
/// Simulated after the trajectory's end.
inline constexpr IntegerRange kTailRange_ms{0, 5000};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SIL_SETTING_RANGES_HPP
