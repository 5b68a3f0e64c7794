// Synchronizer speed difference, thesis eq. 3.4: the one definition every part of amtcal uses
// (TCU, SiL bench, plant outputs, evaluator through the trace).
//   delta omega = omega_driving - omega_driven
//   omega_driving = pi/30 n2 i2todriving (the synchronizer body, i.e. the hub)
//   omega_driven  = pi/30 n1 i1todriven  (the idler gear being engaged)
// The 1/2, 5 and R hubs sit on the output shaft (i2todriving = 1, i1todriven = 1/i); the 3/4 hub
// sits on the input shaft and its idlers on the output shaft (Fig. A.1), so the two products
// swap: the hub turns with n1, the idler with n2 i. The sign is taken so that delta omega is
// negative in every upshift and positive in every downshift (K of eq. 4.1-4.4).
#ifndef AMTCAL_TCU_SYNC_SPEED_DIFFERENCE_HPP
#define AMTCAL_TCU_SYNC_SPEED_DIFFERENCE_HPP

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

/// true where the gear's synchronizer hub sits on the output shaft (1st, 2nd, 5th, R).
constexpr bool sync_hub_on_output_shaft(Gear g) { return (g != Gear::Third) && (g != Gear::Fourth); }

/// eq. 3.4 for the synchronizer of gear g (rad/s), from the input and output shaft speeds n1, n2
/// (1/min); 0 for neutral.
constexpr float sync_speed_difference_rad_s(Gear g, float input_shaft_speed_rpm, float output_shaft_speed_rpm) {
  const float ratio = gear_ratio(g);
  if (ratio <= 0.0F) {
    return 0.0F;
  }
  if (sync_hub_on_output_shaft(g)) {
    return kRpmToRadPerS * (output_shaft_speed_rpm - (input_shaft_speed_rpm / ratio));
  }
  return kRpmToRadPerS * ((output_shaft_speed_rpm * ratio) - input_shaft_speed_rpm);
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SYNC_SPEED_DIFFERENCE_HPP
