// The TCU's diagnostic events, one per monitored fault, each with its DTC (docs/DIAGNOSTICS.md).
// Shared by the event manager (dem), the monitors and the fault reaction policy.
#ifndef AMTCAL_TCU_DIAGNOSTIC_EVENTS_HPP
#define AMTCAL_TCU_DIAGNOSTIC_EVENTS_HPP

#include <cstdint>

namespace amtcal {
namespace tcu {

enum class DemEvent : uint8_t {
  GearPositionRange = 0U,   ///< P1710 shift rod position sensor out of range
  GearPositionRate,         ///< P1711 shift rod position changes faster than possible
  GatePositionRange,        ///< P1712
  GatePositionRate,         ///< P1713
  ClutchPositionRange,      ///< P1714
  ClutchPositionRate,       ///< P1715
  SpeedPlausibility,        ///< P1720 n1 != n2 * ratio with a gear engaged
  AccumulatorPressureLow,   ///< P1730 supply pressure below the shift threshold
  Pcv1OpenCircuit,          ///< P1740
  Pcv1ShortCircuit,         ///< P1741
  Pcv2OpenCircuit,          ///< P1742
  Pcv2ShortCircuit,         ///< P1743
  ClutchValveOpenCircuit,   ///< P1744
  ClutchValveShortCircuit,  ///< P1745
  ShiftTimeout,             ///< P1750 shift not finished in time
  CanTimeoutEms,            ///< U0100 lost communication with the engine ECU
  CanTimeoutEsc,            ///< U0121 lost communication with the brake (ABS/ESC) ECU
  CanTimeoutScu,            ///< U0103 lost communication with the gear shift control module
  CanE2eError,              ///< P1760 CAN frames failing CRC / alive counter / range
  StepOverrun,              ///< P0606 control module processor: 1 ms step overrun
  SensorSignalInvalid,      ///< P1771 non-finite hard-wired sensor value
};
constexpr uint32_t kDemEventCount = 21U;

constexpr uint32_t dem_index(DemEvent e) { return static_cast<uint32_t>(e); }

/// What a monitor says about its event in one step (AUTOSAR Dem_SetEventStatus values).
enum class DemReport : uint8_t { None = 0U, Prepassed = 1U, Prefailed = 2U, Passed = 3U, Failed = 4U };

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_DIAGNOSTIC_EVENTS_HPP
