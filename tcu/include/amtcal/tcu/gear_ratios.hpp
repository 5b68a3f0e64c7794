// Transmission and driveline ratios of the research vehicle (VW Lupo FSI 5-speed AMT,
// thesis Table 2.1 / A.1) and the speed conversions the shift management needs.
// Gear ratios from the tooth counts 38/11, 43/22, 39/33, 39/48, 34/53 (printed 3.455,
// 1.955, 1.182, 0.813, 0.642), reverse 44/13 (3.385), final drive 60/18 (3.33); dynamic
// tyre radius 0.279 m (155/65 R14). Check (thesis §6.2.1): 1660 1/min in 1st -> 1660 /
// 3.455 / 3.33 = 144 1/min at the wheels.
#ifndef AMTCAL_TCU_GEAR_RATIOS_HPP
#define AMTCAL_TCU_GEAR_RATIOS_HPP

#include <cstdint>

#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

constexpr uint32_t kGearCount = 7U;  ///< N, 1..5, R (the values of Gear)
constexpr uint8_t kHighestForwardGear = 5U;
constexpr float kFinalDriveRatio = 3.33F;
constexpr float kTyreRadius_m = 0.279F;
constexpr float kPi = 3.14159265F;
constexpr float kRpmToRadPerS = kPi / 30.0F;
constexpr float kMetresPerSecondToKmh = 3.6F;

/// Transmission ratio n1/n2 per gear, indexed by Gear; 0 for neutral.
inline constexpr float kGearRatios[kGearCount] = {0.0F, 3.455F, 1.955F, 1.182F, 0.813F, 0.642F, 3.385F};

constexpr float gear_ratio(Gear g) {
  const uint32_t i = static_cast<uint32_t>(g);
  return (i < kGearCount) ? kGearRatios[i] : 0.0F;
}

constexpr bool is_forward_gear(Gear g) {
  return (static_cast<uint8_t>(g) >= 1U) && (static_cast<uint8_t>(g) <= kHighestForwardGear);
}

/// Gear number k as a Gear (1..5); anything else gives Neutral.
constexpr Gear forward_gear(uint32_t k) {
  return ((k >= 1U) && (k <= kHighestForwardGear)) ? static_cast<Gear>(static_cast<uint8_t>(k)) : Gear::Neutral;
}

/// Vehicle speed from the transmission output shaft speed n2 (before the final drive).
constexpr float vehicle_speed_kmh_from_output_rpm(float output_shaft_speed_rpm) {
  return ((output_shaft_speed_rpm / kFinalDriveRatio) * kRpmToRadPerS) * kTyreRadius_m * kMetresPerSecondToKmh;
}

/// Transmission input speed n1 (= engine speed with the clutch closed) in gear g at a
/// vehicle speed; 0 in neutral.
constexpr float input_speed_rpm_in_gear(Gear g, float vehicle_speed_kmh) {
  return (((vehicle_speed_kmh / kMetresPerSecondToKmh) / kTyreRadius_m) / kRpmToRadPerS) * kFinalDriveRatio *
         gear_ratio(g);
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_GEAR_RATIOS_HPP
