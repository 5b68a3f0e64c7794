// Driveline shuffle after a shift: the first driveline mode (the vehicle's inertia against the
// compliant driveshafts and tyres, a few Hz) that the clutch's lock-up and the torque hand-back
// excite. Evaluated on the seat acceleration over a window after lock-up, beyond the synchronizer
// window of chapter 4's criteria (docs/SCENARIOS.md, "Shuffle after the vehicle shift").
#ifndef AMTCAL_CALIB_QUALITY_SHUFFLE_HPP
#define AMTCAL_CALIB_QUALITY_SHUFFLE_HPP

#include <optional>
#include <vector>

namespace amtcal::calib {

struct ShuffleCriteria {
  double window_ms = 0.0;          ///< evaluated span after lock-up (the samples there)
  double peak_to_peak_m_s2 = 0.0;  ///< max - min of the acceleration over the window
  std::optional<double> mode_hz;   ///< frequency of the oscillation (from its extrema), if it oscillates
  std::optional<double> decay_ms;  ///< time constant of its envelope (exponential fit to the extrema)
  int extrema = 0;                 ///< half-cycles seen (alternating extrema of the deviation)
};

/// Shuffle of a(t) (samples at strictly increasing t) from from_s over at most window_s. The
/// deviation is taken from the mean of the window's last third (the level it settles at); its
/// half-cycles are the extrema above 2 % of the largest, alternating in sign (the largest of
/// several on one side). mode_hz needs two half-cycles, decay_ms three with decaying magnitudes. Throws
/// std::invalid_argument for columns of different length.
ShuffleCriteria evaluate_shuffle(const std::vector<double>& time_s, const std::vector<double>& accel_m_s2,
                                 double from_s, double window_s);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_QUALITY_SHUFFLE_HPP
