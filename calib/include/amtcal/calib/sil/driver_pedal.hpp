// The driver's accelerator pedal in a vehicle run: the launch pedal until the clutch has locked
// up, then (optionally) the pedal for driving in 1st. The driver sees the lock-up on the car
// (engine and input shaft together in 1st), not in the TCU, so the plant node over a bus can
// drive the same way as the in-process run.
#ifndef AMTCAL_CALIB_DRIVER_PEDAL_HPP
#define AMTCAL_CALIB_DRIVER_PEDAL_HPP

#include <cmath>
#include <optional>

#include "amtcal/plant/plant_io.hpp"
#include "amtcal/tcu/launch_control.hpp"

namespace amtcal::calib {

class DriverPedal {
 public:
  /// lockup: the launch unit's lock-up rule (|n_e - n1| < lockup_slip_rpm for lockup_ms).
  DriverPedal(double launch_pedal_pct, std::optional<double> after_lockup_pct, const tcu::LaunchParams& lockup)
      : pedal_pct_(launch_pedal_pct),
        after_lockup_pct_(after_lockup_pct),
        slip_rpm_(static_cast<double>(lockup.lockup_slip_rpm)),
        lockup_ms_(static_cast<int>(lockup.lockup_ms)) {}
  /// Pedal of the next step after seeing the car in this one (1 ms).
  void step(const plant::PlantOutputs& truth) {
    if (!after_lockup_pct_ || locked_up_) return;
    const bool together =
        truth.engaged_gear == 1 && std::abs(truth.engine_speed_rpm - truth.input_shaft_speed_rpm) < slip_rpm_;
    together_ms_ = together ? together_ms_ + 1 : 0;
    if (together_ms_ >= lockup_ms_) {
      locked_up_ = true;
      pedal_pct_ = *after_lockup_pct_;
    }
  }
  double pedal_pct() const { return pedal_pct_; }

 private:
  double pedal_pct_;
  std::optional<double> after_lockup_pct_;
  double slip_rpm_;
  int lockup_ms_;
  int together_ms_ = 0;
  bool locked_up_ = false;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_DRIVER_PEDAL_HPP
