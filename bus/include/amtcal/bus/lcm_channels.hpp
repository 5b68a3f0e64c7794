// LCM channel names of amtcal's telemetry (docs/BUSES.md). One name per message type.
#ifndef AMTCAL_BUS_LCM_CHANNELS_HPP
#define AMTCAL_BUS_LCM_CHANNELS_HPP

namespace amtcal::bus {

inline constexpr const char* kPlantStateChannel = "AMTCAL_PLANT_STATE";      ///< amtcal_lcm::plant_state
inline constexpr const char* kTcuStateChannel = "AMTCAL_TCU_STATE";          ///< amtcal_lcm::tcu_state
inline constexpr const char* kShiftEventChannel = "AMTCAL_SHIFT_EVENT";      ///< amtcal_lcm::shift_event
inline constexpr const char* kShiftQualityChannel = "AMTCAL_SHIFT_QUALITY";  ///< amtcal_lcm::shift_quality

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_LCM_CHANNELS_HPP
