// Gear set of the 5-speed two-shaft AMT (thesis Table 2.1, Table A.1, Table 2.2): ratios from
// the tooth counts, final drive 60/18, which gate and which side of it each gear sits on, and
// the synchronizer of each gear pair.
#ifndef AMTCAL_PLANT_GEARBOX_HPP
#define AMTCAL_PLANT_GEARBOX_HPP

#include <array>

#include "amtcal/plant/gate_selection.hpp"
#include "amtcal/plant/synchronizer.hpp"

namespace amtcal::plant {

/// Gears are numbered 1..5, −1 = reverse, 0 = neutral / none.
constexpr int kReverseGear = -1;

struct SleeveTravelParams {
  double neutral_band_m = 0.5e-3;  ///< within this the sleeve counts as neutral (stage 0, assumed)
  double sync_point_m = 3.0e-3;    ///< ring contact, start of locking (SPEC §3.9; fixed, as in the thesis §2.1.2)
  double ring_passed_m =
      4.0e-3;  ///< sleeve teeth through the ring's locking toothing: end of unlocking (assumed 1 mm chamfer + tooth)
  double dog_contact_m = 6.1e-3;              ///< sleeve meets the gear's clutch toothing: engaging (SPEC §3.9)
  double end_stop_m = 10.0e-3;                ///< end of travel in gear (SPEC §3.9)
  double synchronous_tolerance_rad_s = 0.05;  ///< |delta omega| below which the ring does not block (assumed)
  /// Elastic contact sleeve -> blocker ring -> cone while locking (assumed): fork, rod, sleeve and
  /// ring compliance, 2 kN/mm, damping ratio ≈ 0.5 with the 0.9 kg moving mass. It makes the
  /// synchronization point move with the shift force, as the thesis observes on the bench (§6.2.1).
  double ring_contact_stiffness_N_m = 2.0e6;
  double ring_contact_damping_N_s_m = 1300.0;
};

struct GearboxParams {
  // Table A.1 tooth counts (driven / driving): 1st 38/11, 2nd 43/22, 3rd 39/33, 4th 39/48,
  // 5th 34/53, reverse 44/13, final drive 60/18.
  std::array<double, 5> forward_ratio = {38.0 / 11.0, 43.0 / 22.0, 39.0 / 33.0, 39.0 / 48.0, 34.0 / 53.0};
  double reverse_ratio = 44.0 / 13.0;
  double final_drive_ratio = 60.0 / 18.0;
  // Table 2.2 friction surfaces, SPEC §3.9 geometry. 1/2 triple cone on the output shaft;
  // 3/4 single cone on the input shaft (eq. 3.4 "swapped"); 5th single cone on the output
  // shaft; reverse assumed like 5th.
  SynchronizerParams sync12{3, 0.060, 6.5 * kRadPerDeg, 0.10, 110.0 * kRadPerDeg, 0.08, 0.076, true};
  SynchronizerParams sync34{1, 0.060, 6.5 * kRadPerDeg, 0.10, 110.0 * kRadPerDeg, 0.08, 0.066, false};
  SynchronizerParams sync5{1, 0.060, 6.5 * kRadPerDeg, 0.10, 110.0 * kRadPerDeg, 0.08, 0.066, true};
  SynchronizerParams sync_reverse{1, 0.060, 6.5 * kRadPerDeg, 0.10, 110.0 * kRadPerDeg, 0.08, 0.066, true};
  SleeveTravelParams travel;
};

/// Ratio of a gear (1..5 or −1); 0 for neutral.
double gear_ratio(const GearboxParams& p, int gear);
/// Gear on a side of a gate (side −1: pushed by PCV2, side +1: pushed by PCV1, Table 2.1);
/// 0 where the gate has no gear on that side (5th and R gates).
int gear_in_gate(Gate gate, int side);
/// Gate and side of a gear.
Gate gate_of_gear(int gear);
int side_of_gear(int gear);
/// Synchronizer of a gear (gear != 0).
const SynchronizerParams& synchronizer_of_gear(const GearboxParams& p, int gear);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_GEARBOX_HPP
