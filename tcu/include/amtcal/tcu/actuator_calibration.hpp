// Every tunable number of the actuator control (trajectory, ASMC, PI baseline, clutch
// controller, current loops) in one struct, with physical units, defaults and the allowed
// ranges the GA and the map generator work within. The TCU reads it (const reference) and
// never writes it. docs/TCU_CONTROL.md explains each value and where it comes from.
#ifndef AMTCAL_TCU_ACTUATOR_CALIBRATION_HPP
#define AMTCAL_TCU_ACTUATOR_CALIBRATION_HPP

#include <cstdint>

#include "amtcal/tcu/asmc.hpp"
#include "amtcal/tcu/clutch_position_controller.hpp"
#include "amtcal/tcu/current_controller.hpp"
#include "amtcal/tcu/position_trajectory.hpp"
#include "amtcal/tcu/sync_pi_controller.hpp"

namespace amtcal {
namespace tcu {

struct ActuatorCalibration {
  TrajectoryParams trajectory;
  AsmcParams asmc;
  SyncPiParams sync_pi;
  ClutchControllerParams clutch;
  CurrentControllerParams pcv_current;     ///< both PCV coils
  CurrentControllerParams clutch_current;  ///< clutch valve coil
  bool pcv1_increases_position;            ///< PCV1 pushing raises gear_position_mm
  bool use_pi_baseline;                    ///< synchronizer: PI instead of ASMC (comparison)
};

/// The default fuzzy rule base (rows s = NB..PB, columns s' = NB..PB), the same for dW and
/// dlambda: large |s| moving away from the surface raises W and lambda (fast reaching), small
/// |s| lowers them (less chattering); even-symmetric.
constexpr uint8_t kDefaultFuzzyRuleCodes[kFuzzyInputSets][kFuzzyInputSets] = {
    {kFuzzyPB, kFuzzyPB, kFuzzyPM, kFuzzyPM, kFuzzyPS, kFuzzyPZ, kFuzzyNZ},
    {kFuzzyPB, kFuzzyPM, kFuzzyPS, kFuzzyPS, kFuzzyPZ, kFuzzyNZ, kFuzzyNZ},
    {kFuzzyPM, kFuzzyPS, kFuzzyPZ, kFuzzyPZ, kFuzzyNZ, kFuzzyNZ, kFuzzyNS},
    {kFuzzyPS, kFuzzyPZ, kFuzzyNZ, kFuzzyNS, kFuzzyNZ, kFuzzyPZ, kFuzzyPS},
    {kFuzzyNS, kFuzzyNZ, kFuzzyNZ, kFuzzyPZ, kFuzzyPZ, kFuzzyPS, kFuzzyPM},
    {kFuzzyNZ, kFuzzyNZ, kFuzzyPZ, kFuzzyPS, kFuzzyPS, kFuzzyPM, kFuzzyPB},
    {kFuzzyNZ, kFuzzyPZ, kFuzzyPS, kFuzzyPM, kFuzzyPM, kFuzzyPB, kFuzzyPB}};

constexpr FuzzyRuleTable default_fuzzy_rules() {
  FuzzyRuleTable t{};
  for (uint32_t i = 0U; i < kFuzzyInputSets; ++i) {
    for (uint32_t j = 0U; j < kFuzzyInputSets; ++j) {
      t.dw_code[i][j] = kDefaultFuzzyRuleCodes[i][j];
      t.dlambda_code[i][j] = kDefaultFuzzyRuleCodes[i][j];
    }
  }
  return t;
}

/// The hand-tuned (trial-and-error) calibration: Table 3.7's "tuning based ASMC", the start
/// of the GA tuning (docs/TUNING.md).
constexpr ActuatorCalibration hand_tuned_actuator_calibration() {
  ActuatorCalibration c{};
  // Trajectory (Fig. 3.1, SPEC §3.9: sync point 3 mm, end stop 10 mm from neutral).
  c.trajectory = TrajectoryParams{20.0F, 3.0F, 10.0F, 100.0F, 100.0F, 100.0F};
  // FSMPC: e in mm, s in mm/s.
  c.asmc.fsmpc =
      SlidingModeParams{38.4F, 0.61F, SuperTwistingParams{1690.0F, 5.0F, 0.5F, 290.0F, 1.0F, 0.0F, 1.0F, true}, 1.0F};
  c.asmc.smpc =
      SlidingModeParams{270.0F, 5.6F, SuperTwistingParams{2000.0F, 15.2F, 0.5F, 100.0F, 1.0F, -1.0F, 0.0F, true}, 1.0F};
  // SMSC: e in rad/s, s in rad/s^2. One-sided, output in [0, 1]: the synchronizer can only brake
  // delta omega, and the least friction torque is the FSMPC's held force that keeps the sleeve
  // at the ring; taking more off only lifts the sleeve off the ring (the detent pulls it back),
  // a dead zone that made the SMSC limit-cycle (ring lift-off and re-impact every 50-70 ms).
  c.asmc.smsc =
      SlidingModeParams{65.0F, 0.002F, SuperTwistingParams{3.7F, 16.8F, 0.5F, 2440.0F, 1.0F, 0.0F, 1.0F, true}, 2.3F};
  c.asmc.position_diff = RobustDifferentiatorParams{111.0F, 59.5F};
  c.asmc.surface_diff = RobustDifferentiatorParams{50000.0F, 300.0F};
  c.asmc.speed_diff = RobustDifferentiatorParams{1333.0F, 37.3F};
  c.asmc.fuzzy = FuzzyTunerParams{0.057F,
                                  0.00083F,
                                  370.0F,
                                  0.86F,
                                  {-3.0F, -2.0F, -1.0F, -0.25F, 0.25F, 1.0F, 2.0F, 3.0F},
                                  1.0F,
                                  default_fuzzy_rules()};
  c.asmc.w_max_pm_s = 5000.0F;
  c.asmc.lambda_max_pm = 100.0F;
  c.asmc.smpc_trigger_mm = 0.09F;
  c.asmc.locking_min_current_A = 0.2F;
  c.asmc.valves = SyncValveParams{0.6F, 2.5F};
  c.asmc.fuzzy_enabled = true;
  c.asmc.smpc_enabled = true;
  c.asmc.smsc_enabled = true;
  c.sync_pi = SyncPiParams{0.18F, 2.4F, 1.0F};
  // Clutch: the plant's valve is closed-centre (eq. 2.10, +-0.05 A overlap around 1.0 A) and the
  // cylinder integrates its flow (~0.8 m/s of travel per A beyond the overlap at 30 bar). W 100,
  // lambda 20 keep the sampled loop (1 ms, coil L/R 2 ms) from oscillating through both metering
  // edges; c1 150 1/s with the boundary layer at 1000 mm/s lets a large error open the valve far
  // (0 -> 7.5 mm in ~85 ms) while a held travel sits within +-0.01 mm; the 0.02 A dither stays
  // inside the overlap. With c1 40, lambda 100, W 200, s0 100 and a 0.05 A dither it limit-cycled
  // at ~140 Hz with +-0.55 A and drew ~1.9 l/min from a 0.8 l/min pump
  // (tests/calib/sil/test_vehicle_clutch_hold.cpp).
  c.clutch = ClutchControllerParams{
      SlidingModeParams{150.0F, 0.0F, SuperTwistingParams{100.0F, 20.0F, 0.5F, 1000.0F, 1.0F, -1.0F, 1.0F, true}, 0.5F},
      RobustDifferentiatorParams{2000.0F, 60.0F},
      1.0F,
      0.0F,
      2.5F,
      0.002F,
      0.02F,
      2.0F,
      8.0F};
  c.pcv_current = CurrentControllerParams{5.0F, 2500.0F, 5.0F, 0.01F, 0.05F, 120.0F, 2.5F, 6.0F};
  c.clutch_current = CurrentControllerParams{5.0F, 2500.0F, 5.0F, 0.01F, 0.02F, 120.0F, 2.5F, 6.0F};
  c.pcv1_increases_position = true;
  c.use_pi_baseline = false;
  return c;
}

}  // namespace tcu
}  // namespace amtcal

// The calibration compiled in from a CSV file (cmake AMTCAL_TCU_CALIBRATION, default
// tcu/calibration/actuator_default.csv, the GA-tuned result of configs/tune_thesis.toml):
// generated by tools/mapgen/amtcal_calgen.py into the build tree, constant data only.
#include "amtcal/tcu/compiled_actuator_calibration.hpp"

namespace amtcal {
namespace tcu {

/// The calibration the TCU runs with (docs/TUNING.md).
constexpr ActuatorCalibration default_actuator_calibration() { return compiled_actuator_calibration(); }

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_ACTUATOR_CALIBRATION_HPP
