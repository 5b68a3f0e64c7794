// Proof that the schema changed no value: the defaults and the range table as they were written
// by hand before the calibration schema (tcu/calibration/schema.toml) existed, positional
// initialisers and all, frozen here; every element of the generated defaults must equal them bit for
// bit (so the SiL results stay identical), and every default must lie within its schema limits.
// Proof that the structs are the schema: every struct generated from it has exactly the members the
// schema gives it, and every schema value is a member of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "amtcal/tcu/actuator_calibration_ranges.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/schema/shift_timeouts_defaults.hpp"
#include "amtcal/tcu/schema/tcu_calibration_values.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace amtcal {
namespace tcu {
namespace {

// The frozen functions initialise the members there were before the schema; a member added to a
// struct since (at its end) is value-initialised here and not compared (kValuesBeforeTheSchema).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
// clang-format off
constexpr ActuatorCalibration legacy_hand_tuned() {
  ActuatorCalibration c{};
  // Trajectory (Fig. 3.1, SPEC §3.9: sync point 3 mm, end stop 10 mm from neutral).
  c.trajectory = TrajectoryParams{20.0F, 3.0F, 10.0F, 100.0F, 100.0F, 100.0F, 1.0F, 3.0F};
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

// synchronize_margin_ms (500) came with the schema: it replaced the fixed 1000 ms Synchronize timeout.
constexpr GearShiftParams legacy_gear_shift() { return GearShiftParams{0.0F, 500.0F, 8.0F, 150U, 500U, 1U}; }

constexpr ShiftFeedbackParams legacy_feedback() {
  return ShiftFeedbackParams{5.0F, 60U, 0.5F, 0.3F, 50.0F, 2.0F, 1.5F, 1.0F, {10.0F, 15.0F, 20.0F, 5.0F}};
}

constexpr LaunchParams legacy_launch() {
  // Launch engine speeds: 1200 1/min at a touch of pedal up to 2800 1/min at full load
  // (a gasoline engine's torque plateau, SPEC §3.2); creep 450 1/min input speed is
  // 4.1 km/h in 1st (109.38 1/min per km/h, gear_ratios.hpp).
  return LaunchParams{
      8.0F, 3.0F,  {3.0F, 30.0F, 60.0F, 100.0F}, {1200.0F, 1600.0F, 2200.0F, 2800.0F}, 450.0F, 5.0F, 8.0F, 60.0F,
      100U, 600.0F};
}

constexpr ShiftStrategyParams legacy_strategy() {
  // Engine speed at the shift point [1/min] per pedal breakpoint 0/20/40/60/80/100 %:
  //   upshift (in the old gear):    comfort 1600 1700 2000 2500 3200 4000
  //                                 middle  1800 2000 2400 3000 3800 4800
  //                                 sport   2200 2500 3000 3800 4800 5800
  //   downshift (in the new gear):  comfort 1200 1300 1500 1900 2500 3200
  //                                 middle  1400 1500 1800 2300 3000 3800
  //                                 sport   1700 1900 2300 2900 3700 4600
  // Vehicle speed = n / (rpm per km/h of the gear): 109.38, 61.90, 37.42, 25.74, 20.33
  // for 1st..5th (gear_ratios.hpp). A downshift into gear k happens at a lower speed than
  // the upshift out of k at every pedal value: that is the hysteresis. Comfort 1->2 at
  // light load 1600 1/min is the thesis's 1650-1660 1/min point (§6.2, Fig. 2.33).
  return ShiftStrategyParams{
      {0.0F, 20.0F, 40.0F, 60.0F, 80.0F, 100.0F},
      {
          {{14.6F, 15.5F, 18.3F, 22.9F, 29.3F, 36.6F},
           {25.9F, 27.5F, 32.3F, 40.4F, 51.7F, 64.6F},
           {42.8F, 45.4F, 53.4F, 66.8F, 85.5F, 106.9F},
           {62.2F, 66.0F, 77.7F, 97.1F, 124.3F, 155.4F}},
          {{16.5F, 18.3F, 21.9F, 27.4F, 34.7F, 43.9F},
           {29.1F, 32.3F, 38.8F, 48.5F, 61.4F, 77.6F},
           {48.1F, 53.4F, 64.1F, 80.2F, 101.5F, 128.3F},
           {69.9F, 77.7F, 93.2F, 116.6F, 147.6F, 186.5F}},
          {{20.1F, 22.9F, 27.4F, 34.7F, 43.9F, 53.0F},
           {35.5F, 40.4F, 48.5F, 61.4F, 77.6F, 93.7F},
           {58.8F, 66.8F, 80.2F, 101.5F, 128.3F, 155.0F},
           {85.5F, 97.1F, 116.6F, 147.6F, 186.5F, 225.3F}},
      },
      {
          {{11.0F, 11.9F, 13.7F, 17.4F, 22.9F, 29.3F},
           {19.4F, 21.0F, 24.2F, 30.7F, 40.4F, 51.7F},
           {32.1F, 34.7F, 40.1F, 50.8F, 66.8F, 85.5F},
           {46.6F, 50.5F, 58.3F, 73.8F, 97.1F, 124.3F}},
          {{12.8F, 13.7F, 16.5F, 21.0F, 27.4F, 34.7F},
           {22.6F, 24.2F, 29.1F, 37.2F, 48.5F, 61.4F},
           {37.4F, 40.1F, 48.1F, 61.5F, 80.2F, 101.5F},
           {54.4F, 58.3F, 69.9F, 89.4F, 116.6F, 147.6F}},
          {{15.5F, 17.4F, 21.0F, 26.5F, 33.8F, 42.1F},
           {27.5F, 30.7F, 37.2F, 46.9F, 59.8F, 74.3F},
           {45.4F, 50.8F, 61.5F, 77.5F, 98.9F, 122.9F},
           {66.0F, 73.8F, 89.4F, 112.7F, 143.7F, 178.7F}},
      },
      6000.0F,  // max engine speed: below the 1.4 FSI's cut-off
      850.0F,   // min engine speed after an upshift (thesis: n1 ~920 1/min after 1->2)
      95.0F,
      85.0F,
      5500.0F,
      5800.0F,
      5.0F,
      5.0F,
      3.0F,
      5.0F,
      1000U,
  };
}

constexpr DiagnosticMonitorParams legacy_monitors() {
  return DiagnosticMonitorParams{
      {2.0F, 2.0F, -1.0F},         // position minimum: gear, gate, clutch [mm]
      {38.0F, 38.0F, 12.0F},       // position maximum (shift trajectories run 10-30 mm; clutch 8 mm travel)
      {1500.0F, 1500.0F, 800.0F},  // max rate [mm/s]: 10 mm in 75 ms is 133 mm/s
      50.0F,
      0.03F,
      300.0F,
      25.0F,  // below: no shift (the pump restarts at 28.8 bar in normal operation)
      28.0F,
      0.3F,
      0.05F,
      6.5F,  // the driver's chopper limits at 7 A
      1.5F,
      1500U,  // the thesis's whole 1->2 shift takes about 0.95 s (Fig. 2.33)
  };
}

namespace legacy_dem_defaults {
// Debounce profiles (counter steps per 1 ms report; see docs/DIAGNOSTICS.md).
//                                  inc dec  fail  pass  jump up  jump down
constexpr DemDebounceParams kElectrical{10, 2, 100, -100, true, 0, true, 0};   // fail 10 ms, heal 50 ms
constexpr DemDebounceParams kPlausibility{2, 1, 100, -100, true, 0, true, 0};  // fail 50 ms, heal 100 ms
constexpr DemDebounceParams kPressure{1, 1, 200, -200, true, 0, true, 0};      // fail 200 ms, heal 200 ms
constexpr DemDebounceParams kPerFrame{25, 5, 100, -100, false, 0, false, 0};   // 4 bad frames fail, 40 good heal
constexpr DemDebounceParams kOverrun{20, 1, 100, -100, false, 0, false, 0};    // sustained overruns only
constexpr DemDebounceParams kDirect{1, 1, 1, -1, false, 0, false, 0};          // monitor reports Failed/Passed

constexpr uint8_t kAging = 40U;  // warm-up cycles, the usual OBD figure

constexpr uint32_t dtc_p(uint32_t code_hex) { return code_hex << 8U; }              // P-code: bits 15..14 = 00
constexpr uint32_t dtc_u(uint32_t code_hex) { return (0xC000U | code_hex) << 8U; }  // U-code: bits 15..14 = 11
}  // namespace legacy_dem_defaults

constexpr DemParams legacy_dem() {
  using namespace legacy_dem_defaults;
  // dtc, debounce, confirmation cycles, aging cycles, warning lamp
  return DemParams{{
      {dtc_p(0x1710U), kElectrical, 1U, kAging, true},    // GearPositionRange
      {dtc_p(0x1711U), kPlausibility, 1U, kAging, true},  // GearPositionRate
      {dtc_p(0x1712U), kElectrical, 1U, kAging, true},    // GatePositionRange
      {dtc_p(0x1713U), kPlausibility, 1U, kAging, true},  // GatePositionRate
      {dtc_p(0x1714U), kElectrical, 1U, kAging, true},    // ClutchPositionRange
      {dtc_p(0x1715U), kPlausibility, 1U, kAging, true},  // ClutchPositionRate
      {dtc_p(0x1720U), kPlausibility, 2U, kAging, true},  // SpeedPlausibility
      {dtc_p(0x1730U), kPressure, 1U, kAging, true},      // AccumulatorPressureLow
      {dtc_p(0x1740U), kElectrical, 1U, kAging, true},    // Pcv1OpenCircuit
      {dtc_p(0x1741U), kElectrical, 1U, kAging, true},    // Pcv1ShortCircuit
      {dtc_p(0x1742U), kElectrical, 1U, kAging, true},    // Pcv2OpenCircuit
      {dtc_p(0x1743U), kElectrical, 1U, kAging, true},    // Pcv2ShortCircuit
      {dtc_p(0x1744U), kElectrical, 1U, kAging, true},    // ClutchValveOpenCircuit
      {dtc_p(0x1745U), kElectrical, 1U, kAging, true},    // ClutchValveShortCircuit
      {dtc_p(0x1750U), kDirect, 1U, kAging, true},        // ShiftTimeout
      {dtc_u(0x0100U), kDirect, 1U, kAging, true},        // CanTimeoutEms
      {dtc_u(0x0121U), kDirect, 1U, kAging, false},       // CanTimeoutEsc
      {dtc_u(0x0103U), kDirect, 1U, kAging, false},       // CanTimeoutScu
      {dtc_p(0x1760U), kPerFrame, 2U, kAging, false},     // CanE2eError
      {dtc_p(0x0606U), kOverrun, 1U, kAging, true},       // StepOverrun
      {dtc_p(0x1771U), kElectrical, 1U, kAging, true},    // SensorSignalInvalid
  }};
}

constexpr FaultReactionParams legacy_reaction() {
  constexpr FaultReaction kNone = FaultReaction::None;
  constexpr FaultReaction kHold = FaultReaction::HoldGear;
  constexpr FaultReaction kLimp = FaultReaction::LimpHome;
  constexpr FaultReaction kOpen = FaultReaction::ClutchOpenNeutral;
  // first, last, blocks shifting, latched
  return FaultReactionParams{
      {
          {kHold, kHold, true, true},                        // GearPositionRange: sleeve position unknown
          {kHold, kHold, true, true},                        // GearPositionRate
          {kHold, kHold, true, true},                        // GatePositionRange
          {kHold, kHold, true, true},                        // GatePositionRate
          {kOpen, kOpen, true, true},                        // ClutchPositionRange: hold at speed, neutral when slow
          {kOpen, kOpen, true, true},                        // ClutchPositionRate
          {kLimp, kLimp, false, true},                       // SpeedPlausibility: the strategy's speeds are doubtful
          {kHold, kHold, true, false},                       // AccumulatorPressureLow: heals when the pump recovers
          {kHold, kHold, true, true},                        // Pcv1OpenCircuit
          {kHold, kHold, true, true},                        // Pcv1ShortCircuit
          {kHold, kHold, true, true},                        // Pcv2OpenCircuit
          {kHold, kHold, true, true},                        // Pcv2ShortCircuit
          {kOpen, kOpen, true, true},                        // ClutchValveOpenCircuit
          {kOpen, kOpen, true, true},                        // ClutchValveShortCircuit
          {FaultReaction::RetryShift, kOpen, false, false},  // ShiftTimeout: the escalation ladder
          {kLimp, kLimp, false, false},                      // CanTimeoutEms: no torque intervention, no pedal
          {kNone, kNone, false, false},                      // CanTimeoutEsc: DTC only (vehicle speed comes from n2)
          {kNone, kNone, false, false},                      // CanTimeoutScu: DTC only (mode falls back, tips ignored)
          {kNone, kNone, false, false},                      // CanE2eError: frames are already discarded
          {kHold, kHold, false, true},                       // StepOverrun: control timing not guaranteed
          {kHold, kHold, false, true},                       // SensorSignalInvalid
      },
      Gear::Third,  // limp-home gear: ~100 km/h below 4000 1/min
      Gear::First,  // drive-off and creeping in limp home
      10.0F,
      6000.0F,
  };
}

constexpr ActuatorParamRange kLegacyRanges[87] = {
    {"trajectory.neutral_mm", "mm", 10.0F, 30.0F, 0.1F, ActuatorParamId::TrajectoryNeutral},
    {"trajectory.sync_offset_mm", "mm", 1.0F, 8.0F, 0.1F, ActuatorParamId::TrajectorySyncOffset},
    {"trajectory.end_offset_mm", "mm", 4.0F, 15.0F, 0.1F, ActuatorParamId::TrajectoryEndOffset},
    {"trajectory.t1_ms", "ms", 1.0F, 2000.0F, 1.0F, ActuatorParamId::TrajectoryT1},
    {"trajectory.t2_ms", "ms", 1.0F, 2000.0F, 1.0F, ActuatorParamId::TrajectoryT2},
    {"trajectory.t3_ms", "ms", 1.0F, 2000.0F, 1.0F, ActuatorParamId::TrajectoryT3},
    {"asmc.fsmpc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::FsmpcC1},
    {"asmc.fsmpc.c2", "1/(mm^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::FsmpcC2},
    {"asmc.fsmpc.law.lambda_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::FsmpcLambda},
    {"asmc.fsmpc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::FsmpcW},
    {"asmc.fsmpc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::FsmpcRho},
    {"asmc.fsmpc.law.boundary_layer", "mm/s", 0.1F, 1000.0F, 0.1F, ActuatorParamId::FsmpcBoundaryLayer},
    {"asmc.fsmpc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::FsmpcCurrentSpan},
    {"asmc.smpc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::SmpcC1},
    {"asmc.smpc.c2", "1/(mm^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::SmpcC2},
    {"asmc.smpc.law.lambda_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::SmpcLambda},
    {"asmc.smpc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::SmpcW},
    {"asmc.smpc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::SmpcRho},
    {"asmc.smpc.law.boundary_layer", "mm/s", 0.1F, 1000.0F, 0.1F, ActuatorParamId::SmpcBoundaryLayer},
    {"asmc.smpc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::SmpcCurrentSpan},
    {"asmc.smpc_trigger_mm", "mm", 0.01F, 5.0F, 0.01F, ActuatorParamId::SmpcTrigger},
    {"asmc.locking_min_current_A", "A", 0.0F, 1.0F, 0.01F, ActuatorParamId::LockingMinCurrent},
    {"asmc.smsc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::SmscC1},
    {"asmc.smsc.c2", "1/((rad/s)^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::SmscC2},
    {"asmc.smsc.law.lambda_pm", "permille/(rad/s^2)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::SmscLambda},
    {"asmc.smsc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::SmscW},
    {"asmc.smsc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::SmscRho},
    {"asmc.smsc.law.boundary_layer", "rad/s^2", 0.1F, 10000.0F, 0.1F, ActuatorParamId::SmscBoundaryLayer},
    {"asmc.smsc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::SmscCurrentSpan},
    {"asmc.position_diff.psi", "mm/s^2", 1.0F, 100000.0F, 1.0F, ActuatorParamId::PositionDiffPsi},
    {"asmc.position_diff.theta", "mm^0.5/s", 1.0F, 2000.0F, 0.1F, ActuatorParamId::PositionDiffTheta},
    {"asmc.surface_diff.psi", "mm/s^3", 1.0F, 1000000.0F, 1.0F, ActuatorParamId::SurfaceDiffPsi},
    {"asmc.surface_diff.theta", "(mm/s)^0.5/s", 1.0F, 5000.0F, 0.1F, ActuatorParamId::SurfaceDiffTheta},
    {"asmc.speed_diff.psi", "rad/s^3", 1.0F, 1000000.0F, 1.0F, ActuatorParamId::SpeedDiffPsi},
    {"asmc.speed_diff.theta", "(rad/s)^0.5/s", 1.0F, 5000.0F, 0.1F, ActuatorParamId::SpeedDiffTheta},
    {"asmc.fuzzy.k_s", "s/mm", 0.0001F, 10.0F, 0.0001F, ActuatorParamId::FuzzyKs},
    {"asmc.fuzzy.k_s_dot", "s^2/mm", 0.000001F, 1.0F, 0.000001F, ActuatorParamId::FuzzyKsDot},
    {"asmc.fuzzy.k_dw_pm_s", "permille/s", 0.0F, 2000.0F, 0.1F, ActuatorParamId::FuzzyKdW},
    {"asmc.fuzzy.k_dlambda_pm", "permille/(mm/s)^rho", 0.0F, 50.0F, 0.01F, ActuatorParamId::FuzzyKdLambda},
    {"asmc.fuzzy.output_half_width", "-", 0.1F, 3.0F, 0.01F, ActuatorParamId::FuzzyOutputHalfWidth},
    {"asmc.fuzzy.output_centre[0]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNB},
    {"asmc.fuzzy.output_centre[1]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNM},
    {"asmc.fuzzy.output_centre[2]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNS},
    {"asmc.fuzzy.output_centre[3]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNZ},
    {"asmc.fuzzy.output_centre[4]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePZ},
    {"asmc.fuzzy.output_centre[5]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePS},
    {"asmc.fuzzy.output_centre[6]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePM},
    {"asmc.fuzzy.output_centre[7]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePB},
    {"asmc.w_max_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::AsmcWMax},
    {"asmc.lambda_max_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::AsmcLambdaMax},
    {"asmc.valves.opening_current_A", "A", 0.0F, 1.5F, 0.01F, ActuatorParamId::ValveOpeningCurrent},
    {"asmc.valves.max_current_A", "A", 0.5F, 7.0F, 0.01F, ActuatorParamId::ValveMaxCurrent},
    {"sync_pi.kp_per_mm", "1/mm", 0.0F, 10.0F, 0.001F, ActuatorParamId::SyncPiKp},
    {"sync_pi.ki_per_mm_s", "1/(mm s)", 0.0F, 100.0F, 0.01F, ActuatorParamId::SyncPiKi},
    {"sync_pi.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::SyncPiCurrentSpan},
    {"clutch.smc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::ClutchC1},
    {"clutch.smc.c2", "1/(mm^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::ClutchC2},
    {"clutch.smc.law.lambda_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::ClutchLambda},
    {"clutch.smc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::ClutchW},
    {"clutch.smc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::ClutchRho},
    {"clutch.smc.law.boundary_layer", "mm/s", 0.1F, 1000.0F, 0.1F, ActuatorParamId::ClutchBoundaryLayer},
    {"clutch.smc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::ClutchCurrentSpan},
    {"clutch.diff.psi", "mm/s^2", 1.0F, 100000.0F, 1.0F, ActuatorParamId::ClutchDiffPsi},
    {"clutch.diff.theta", "mm^0.5/s", 1.0F, 2000.0F, 0.1F, ActuatorParamId::ClutchDiffTheta},
    {"clutch.hold_current_A", "A", 0.0F, 2.5F, 0.01F, ActuatorParamId::ClutchHoldCurrent},
    {"clutch.min_current_A", "A", 0.0F, 2.5F, 0.01F, ActuatorParamId::ClutchMinCurrent},
    {"clutch.max_current_A", "A", 0.5F, 7.0F, 0.01F, ActuatorParamId::ClutchMaxCurrent},
    {"clutch.slip_kp_mm_rpm", "mm/(1/min)", 0.0F, 0.1F, 0.0001F, ActuatorParamId::ClutchSlipKp},
    {"clutch.slip_ki_mm_rpm_s", "mm/(1/min s)", 0.0F, 1.0F, 0.0001F, ActuatorParamId::ClutchSlipKi},
    {"clutch.slip_correction_limit_mm", "mm", 0.0F, 8.0F, 0.01F, ActuatorParamId::ClutchSlipCorrectionLimit},
    {"clutch.max_travel_mm", "mm", 1.0F, 12.0F, 0.1F, ActuatorParamId::ClutchMaxTravel},
    {"pcv_current.kp_V_A", "V/A", 0.0F, 50.0F, 0.01F, ActuatorParamId::PcvCurrentKp},
    {"pcv_current.ki_V_As", "V/(A s)", 0.0F, 20000.0F, 1.0F, ActuatorParamId::PcvCurrentKi},
    {"pcv_current.resistance_ff_ohm", "ohm", 0.0F, 20.0F, 0.01F, ActuatorParamId::PcvCurrentResistanceFf},
    {"pcv_current.inductance_ff_H", "H", 0.0F, 0.05F, 0.0001F, ActuatorParamId::PcvCurrentInductanceFf},
    {"pcv_current.dither_amplitude_A", "A", 0.0F, 0.3F, 0.001F, ActuatorParamId::PcvDitherAmplitude},
    {"pcv_current.dither_frequency_Hz", "Hz", 0.0F, 400.0F, 1.0F, ActuatorParamId::PcvDitherFrequency},
    {"pcv_current.current_limit_A", "A", 0.1F, 7.0F, 0.01F, ActuatorParamId::PcvCurrentLimit},
    {"pcv_current.battery_min_V", "V", 1.0F, 16.0F, 0.1F, ActuatorParamId::PcvBatteryMin},
    {"clutch_current.kp_V_A", "V/A", 0.0F, 50.0F, 0.01F, ActuatorParamId::ClutchValveCurrentKp},
    {"clutch_current.ki_V_As", "V/(A s)", 0.0F, 20000.0F, 1.0F, ActuatorParamId::ClutchValveCurrentKi},
    {"clutch_current.resistance_ff_ohm", "ohm", 0.0F, 20.0F, 0.01F, ActuatorParamId::ClutchValveCurrentResistanceFf},
    {"clutch_current.inductance_ff_H", "H", 0.0F, 0.05F, 0.0001F, ActuatorParamId::ClutchValveCurrentInductanceFf},
    {"clutch_current.dither_amplitude_A", "A", 0.0F, 0.3F, 0.001F, ActuatorParamId::ClutchValveDitherAmplitude},
    {"clutch_current.dither_frequency_Hz", "Hz", 0.0F, 400.0F, 1.0F, ActuatorParamId::ClutchValveDitherFrequency},
    {"clutch_current.current_limit_A", "A", 0.1F, 7.0F, 0.01F, ActuatorParamId::ClutchValveCurrentLimit},
    {"clutch_current.battery_min_V", "V", 1.0F, 16.0F, 0.1F, ActuatorParamId::ClutchValveBatteryMin},
};
// clang-format on

TcuCalibration legacy_calibration(const ActuatorCalibration& actuator) {
  TcuCalibration c{};
  c.actuator = actuator;
  c.shift_management = ShiftManagementParams{legacy_strategy(), legacy_monitors(), legacy_dem(), legacy_reaction()};
  c.gear_shift = legacy_gear_shift();
  c.feedback = legacy_feedback();
  c.launch = legacy_launch();
  c.reengage_slip_ramp_ms = 300U;
  c.trajectory_maps = &kCompiledTrajectoryMaps;
  return c;
}
#pragma GCC diagnostic pop

// The values the functions above hold, by schema name without element indices, and their element
// count. A value added to the schema since has no frozen default to compare with: the limit and
// struct checks below cover it.
constexpr const char* kValuesBeforeTheSchema[] = {"trajectory.neutral_mm",
                                                  "trajectory.sync_offset_mm",
                                                  "trajectory.end_offset_mm",
                                                  "trajectory.t1_ms",
                                                  "trajectory.t2_ms",
                                                  "trajectory.t3_ms",
                                                  "asmc.fsmpc.c1_per_s",
                                                  "asmc.fsmpc.c2",
                                                  "asmc.fsmpc.law.lambda_pm",
                                                  "asmc.fsmpc.law.w_pm_s",
                                                  "asmc.fsmpc.law.rho",
                                                  "asmc.fsmpc.law.boundary_layer",
                                                  "asmc.fsmpc.current_span_A",
                                                  "asmc.smpc.c1_per_s",
                                                  "asmc.smpc.c2",
                                                  "asmc.smpc.law.lambda_pm",
                                                  "asmc.smpc.law.w_pm_s",
                                                  "asmc.smpc.law.rho",
                                                  "asmc.smpc.law.boundary_layer",
                                                  "asmc.smpc.current_span_A",
                                                  "asmc.smpc_trigger_mm",
                                                  "asmc.locking_min_current_A",
                                                  "asmc.smsc.c1_per_s",
                                                  "asmc.smsc.c2",
                                                  "asmc.smsc.law.lambda_pm",
                                                  "asmc.smsc.law.w_pm_s",
                                                  "asmc.smsc.law.rho",
                                                  "asmc.smsc.law.boundary_layer",
                                                  "asmc.smsc.current_span_A",
                                                  "asmc.position_diff.psi",
                                                  "asmc.position_diff.theta",
                                                  "asmc.surface_diff.psi",
                                                  "asmc.surface_diff.theta",
                                                  "asmc.speed_diff.psi",
                                                  "asmc.speed_diff.theta",
                                                  "asmc.fuzzy.k_s",
                                                  "asmc.fuzzy.k_s_dot",
                                                  "asmc.fuzzy.k_dw_pm_s",
                                                  "asmc.fuzzy.k_dlambda_pm",
                                                  "asmc.fuzzy.output_half_width",
                                                  "asmc.fuzzy.output_centre",
                                                  "asmc.w_max_pm_s",
                                                  "asmc.lambda_max_pm",
                                                  "asmc.valves.opening_current_A",
                                                  "asmc.valves.max_current_A",
                                                  "sync_pi.kp_per_mm",
                                                  "sync_pi.ki_per_mm_s",
                                                  "sync_pi.current_span_A",
                                                  "clutch.smc.c1_per_s",
                                                  "clutch.smc.c2",
                                                  "clutch.smc.law.lambda_pm",
                                                  "clutch.smc.law.w_pm_s",
                                                  "clutch.smc.law.rho",
                                                  "clutch.smc.law.boundary_layer",
                                                  "clutch.smc.current_span_A",
                                                  "clutch.diff.psi",
                                                  "clutch.diff.theta",
                                                  "clutch.hold_current_A",
                                                  "clutch.min_current_A",
                                                  "clutch.max_current_A",
                                                  "clutch.slip_kp_mm_rpm",
                                                  "clutch.slip_ki_mm_rpm_s",
                                                  "clutch.slip_correction_limit_mm",
                                                  "clutch.max_travel_mm",
                                                  "pcv_current.kp_V_A",
                                                  "pcv_current.ki_V_As",
                                                  "pcv_current.resistance_ff_ohm",
                                                  "pcv_current.inductance_ff_H",
                                                  "pcv_current.dither_amplitude_A",
                                                  "pcv_current.dither_frequency_Hz",
                                                  "pcv_current.current_limit_A",
                                                  "pcv_current.battery_min_V",
                                                  "clutch_current.kp_V_A",
                                                  "clutch_current.ki_V_As",
                                                  "clutch_current.resistance_ff_ohm",
                                                  "clutch_current.inductance_ff_H",
                                                  "clutch_current.dither_amplitude_A",
                                                  "clutch_current.dither_frequency_Hz",
                                                  "clutch_current.current_limit_A",
                                                  "clutch_current.battery_min_V",
                                                  "asmc.fsmpc.law.integrator_limit",
                                                  "asmc.fsmpc.law.output_min",
                                                  "asmc.fsmpc.law.output_max",
                                                  "asmc.fsmpc.law.bounded",
                                                  "asmc.smpc.law.integrator_limit",
                                                  "asmc.smpc.law.output_min",
                                                  "asmc.smpc.law.output_max",
                                                  "asmc.smpc.law.bounded",
                                                  "asmc.smsc.law.integrator_limit",
                                                  "asmc.smsc.law.output_min",
                                                  "asmc.smsc.law.output_max",
                                                  "asmc.smsc.law.bounded",
                                                  "clutch.smc.law.integrator_limit",
                                                  "clutch.smc.law.output_min",
                                                  "clutch.smc.law.output_max",
                                                  "clutch.smc.law.bounded",
                                                  "asmc.fuzzy_enabled",
                                                  "asmc.smpc_enabled",
                                                  "asmc.smsc_enabled",
                                                  "pcv1_increases_position",
                                                  "use_pi_baseline",
                                                  "gear_shift.intervention_torque_Nm",
                                                  "gear_shift.max_torque_Nm",
                                                  "gear_shift.clutch_open_mm",
                                                  "gear_shift.torque_ramp_ms",
                                                  "gear_shift.synchronize_margin_ms",
                                                  "gear_shift.max_retries",
                                                  "feedback.torque_reduced_tolerance_Nm",
                                                  "feedback.torque_reduction_delay_ms",
                                                  "feedback.clutch_open_tolerance_mm",
                                                  "feedback.clutch_closed_tolerance_mm",
                                                  "feedback.sync_speed_threshold_rpm",
                                                  "feedback.sleeve_neutral_tolerance_mm",
                                                  "feedback.sleeve_engaged_tolerance_mm",
                                                  "feedback.gate_tolerance_mm",
                                                  "feedback.gate_position_mm",
                                                  "launch.launch_max_speed_kmh",
                                                  "launch.pedal_launch_pct",
                                                  "launch.pedal_axis_pct",
                                                  "launch.launch_engine_speed_rpm",
                                                  "launch.creep_input_speed_rpm",
                                                  "launch.kiss_point_mm",
                                                  "launch.clutch_open_mm",
                                                  "launch.lockup_slip_rpm",
                                                  "launch.lockup_ms",
                                                  "launch.min_engine_speed_rpm",
                                                  "reengage_slip_ramp_ms",
                                                  "strategy.pedal_axis_pct",
                                                  "strategy.upshift_kmh",
                                                  "strategy.downshift_kmh",
                                                  "strategy.max_engine_speed_rpm",
                                                  "strategy.min_engine_speed_rpm",
                                                  "strategy.kickdown_on_pct",
                                                  "strategy.kickdown_off_pct",
                                                  "strategy.kickdown_target_rpm",
                                                  "strategy.kickdown_upshift_rpm",
                                                  "strategy.power_torque_threshold_Nm",
                                                  "strategy.power_pedal_threshold_pct",
                                                  "strategy.reverse_max_speed_kmh",
                                                  "strategy.launch_max_speed_kmh",
                                                  "strategy.min_dwell_ms",
                                                  "monitors.position_min_mm",
                                                  "monitors.position_max_mm",
                                                  "monitors.position_max_rate_mm_s",
                                                  "monitors.speed_tolerance_rpm",
                                                  "monitors.speed_tolerance_fraction",
                                                  "monitors.speed_test_min_rpm",
                                                  "monitors.accumulator_min_bar",
                                                  "monitors.accumulator_recover_bar",
                                                  "monitors.valve_open_min_command_A",
                                                  "monitors.valve_open_max_current_A",
                                                  "monitors.valve_short_current_A",
                                                  "monitors.valve_short_excess_A",
                                                  "monitors.shift_timeout_ms",
                                                  "dem.event.dtc",
                                                  "dem.event.debounce.increment",
                                                  "dem.event.debounce.decrement",
                                                  "dem.event.debounce.failed_threshold",
                                                  "dem.event.debounce.passed_threshold",
                                                  "dem.event.debounce.jump_up",
                                                  "dem.event.debounce.jump_up_value",
                                                  "dem.event.debounce.jump_down",
                                                  "dem.event.debounce.jump_down_value",
                                                  "dem.event.confirmation_threshold",
                                                  "dem.event.aging_threshold",
                                                  "dem.event.warning_indicator",
                                                  "reaction.event.first",
                                                  "reaction.event.last",
                                                  "reaction.event.blocks_shifting",
                                                  "reaction.event.latched",
                                                  "reaction.limp_home_gear",
                                                  "reaction.limp_home_launch_gear",
                                                  "reaction.low_speed_kmh",
                                                  "reaction.max_engine_speed_rpm"};
constexpr int kElementsBeforeTheSchema = 663;

std::string without_indices(const char* name) {
  std::string out;
  bool in_index = false;
  for (const char* c = name; *c != '\0'; ++c) {
    in_index = (*c == '[') || (in_index && *c != ']');
    if (!in_index && *c != ']') out += *c;
  }
  return out;
}

bool before_the_schema(const std::string& value) {
  return std::find(std::begin(kValuesBeforeTheSchema), std::end(kValuesBeforeTheSchema), value) !=
         std::end(kValuesBeforeTheSchema);
}

template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

struct Comparison {
  int elements = 0;
  int compared = 0;
  int different = 0;
  std::set<std::string> values;
  template <typename T>
  void operator()(const schema::ValueLimits& l, const T& a, const T& b) {
    ++elements;
    const std::string value = without_indices(l.name);
    if (!before_the_schema(value)) return;
    ++compared;
    values.insert(value);
    if (!same_bits(a, b)) {
      ++different;
      ADD_FAILURE() << l.name << " (" << l.member << ") differs from the value before the schema";
    }
  }
};

TEST(CalibrationSchema, DefaultsAreBitIdenticalToTheHandWrittenOnes) {
  TcuCalibration now = default_calibration();
  now.actuator = hand_tuned_actuator_calibration();
  Comparison cmp;
  schema::visit_values(now, legacy_calibration(legacy_hand_tuned()), cmp);
  EXPECT_EQ(cmp.elements, static_cast<int>(schema::kValueElementCount));
  // Every value and element of before is still there and compared.
  EXPECT_EQ(cmp.values.size(), std::size(kValuesBeforeTheSchema));
  EXPECT_EQ(cmp.compared, kElementsBeforeTheSchema);
  EXPECT_EQ(cmp.different, 0);
  // The parts the schema does not list element by element: the coded rule base and the maps.
  EXPECT_TRUE(same_bits(now.actuator.asmc.fuzzy.rules, legacy_hand_tuned().asmc.fuzzy.rules));
  EXPECT_EQ(default_calibration().trajectory_maps, &kCompiledTrajectoryMaps);
}

// Every range written by hand is in the table, unchanged and in the same order (the GA's gene
// order); a GA-tunable float added to the schema since may stand between them.
TEST(CalibrationSchema, RangeTableIsTheHandWrittenOne) {
  uint32_t i = 0U;
  for (const ActuatorParamRange& b : kLegacyRanges) {
    while (i < kActuatorParamCount && std::string(kActuatorParamRanges[i].name) != b.name) ++i;
    ASSERT_LT(i, kActuatorParamCount) << b.name << " is missing from the table or out of order";
    const ActuatorParamRange& a = kActuatorParamRanges[i];
    EXPECT_EQ(std::string(a.unit), b.unit) << a.name;
    EXPECT_TRUE(same_bits(a.min, b.min) && same_bits(a.max, b.max) && same_bits(a.precision, b.precision)) << a.name;
    EXPECT_EQ(a.id, b.id) << a.name;
    ++i;
  }
  // The GA-tunable floats are the first rows of the calibration file, in id order.
  for (uint32_t k = 0U; k < kActuatorParamCount; ++k) {
    EXPECT_EQ(std::string(kActuatorFields[k].name), kActuatorParamRanges[k].name);
  }
}

TEST(CalibrationSchema, StateTimeoutsComeFromTheSchema) {
  const ShiftTransitionTable& t = shift_transition_table();
  const uint16_t before[kShiftTransitionCount] = {
      0U, 0U, 150U, 0U, 200U, 0U, 0U, 300U, 300U, 0U, 200U, 0U, kTimeoutFollowsTrajectory, 0U, 800U, 0U, 0U};
  for (uint32_t i = 0U; i < kShiftTransitionCount; ++i) EXPECT_EQ(t[i].timeout_ms, before[i]) << "row " << i;
  EXPECT_EQ(t[2].timeout_ms, kTorqueDownTimeout_ms);
  EXPECT_EQ(t[12].timeout_ms, kTimeoutFollowsTrajectory);
}

struct WithinLimits {
  template <typename T>
  void operator()(const schema::ValueLimits& l, const T& a, const T&) {
    double v = 0.0;
    if constexpr (std::is_enum_v<T>) {
      v = static_cast<double>(static_cast<std::underlying_type_t<T>>(a));
    } else {
      v = static_cast<double>(a);
    }
    EXPECT_TRUE(v >= l.min && v <= l.max) << l.name << " = " << v << " outside [" << l.min << ", " << l.max << "]";
    EXPECT_GT(l.resolution, 0.0) << l.name;
  }
};

TEST(CalibrationSchema, EveryDefaultIsWithinItsLimits) {
  TcuCalibration hand = default_calibration();
  hand.actuator = hand_tuned_actuator_calibration();
  WithinLimits check;
  schema::visit_values(default_calibration(), default_calibration(), check);
  schema::visit_values(hand, hand, check);
  EXPECT_TRUE(actuator_calibration_valid(hand_tuned_actuator_calibration()));
}

// Stands in for any member in an aggregate initializer (unevaluated only): it converts to the
// member's type, and an array member takes one per element (brace elision).
struct AnyMember {
  template <typename U>
  operator U() const;  // NOLINT(google-explicit-constructor)
};

template <typename T, typename Indices, typename = void>
struct TakesInitializers : std::false_type {};
template <typename T, std::size_t... I>
struct TakesInitializers<T, std::index_sequence<I...>, std::void_t<decltype(T{(static_cast<void>(I), AnyMember{})...})>>
    : std::true_type {};

/// T{x1, ..., xn} compiles: T has at least n initializer slots (members, elements of array members).
template <typename T, std::size_t N>
constexpr bool kTakes = TakesInitializers<T, std::make_index_sequence<N>>::value;

struct SlotCheck {
  uint32_t structs = 0U;
  bool tcu_calibration = false;
  template <typename T, uint32_t Slots>
  void operator()(schema::StructSlots<T, Slots>, const char* name) {
    ++structs;
    tcu_calibration = tcu_calibration || std::is_same_v<T, TcuCalibration>;
    EXPECT_TRUE((kTakes<T, Slots>)) << name << " has fewer members than schema.toml gives it (" << Slots << " slots)";
    EXPECT_FALSE((kTakes<T, Slots + 1U>)) << name << " has a member schema.toml does not give it";
  }
};

TEST(CalibrationSchema, EveryStructHasTheMembersOfTheSchema) {
  SlotCheck check;
  schema::visit_structs(check);
  EXPECT_EQ(check.structs, schema::kStructCount);
  EXPECT_TRUE(check.tcu_calibration);  // and every struct it holds, before it
}

// What the slot check sees: SuperTwistingParams with one member more, and with an array of two.
struct SuperTwistingParamsPlusOne {
  SuperTwistingParams law;
  float extra_gain;
};
struct TwoLaws {
  float w_pm_s[2];
};

TEST(CalibrationSchema, SlotCountSeesAMemberTheSchemaLacks) {
  EXPECT_TRUE((kTakes<SuperTwistingParams, 8U>));
  EXPECT_FALSE((kTakes<SuperTwistingParams, 9U>));
  EXPECT_TRUE((kTakes<SuperTwistingParamsPlusOne, 2U>));
  EXPECT_FALSE((kTakes<SuperTwistingParamsPlusOne, 3U>));
  EXPECT_TRUE((kTakes<TwoLaws, 2U>));
  EXPECT_FALSE((kTakes<TwoLaws, 3U>));
}

struct Extents {
  const unsigned char* base = nullptr;
  std::vector<std::pair<std::size_t, std::size_t>> at;  // offset in TcuCalibration, size
  template <typename T>
  void operator()(const schema::ValueLimits&, const T& a, const T&) {
    at.emplace_back(static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(&a) - base), sizeof(T));
  }
};

TEST(CalibrationSchema, EveryValueIsAMemberOfItsOwn) {
  const TcuCalibration c{};
  Extents e;
  e.base = reinterpret_cast<const unsigned char*>(&c);
  schema::visit_values(c, c, e);
  ASSERT_EQ(e.at.size(), static_cast<std::size_t>(schema::kValueElementCount));
  std::sort(e.at.begin(), e.at.end());
  for (std::size_t i = 1U; i < e.at.size(); ++i) {
    EXPECT_LE(e.at[i - 1U].first + e.at[i - 1U].second, e.at[i].first)
        << "two values share the byte at " << e.at[i].first;
  }
  EXPECT_LE(e.at.back().first + e.at.back().second, sizeof(TcuCalibration));
}

}  // namespace
}  // namespace tcu
}  // namespace amtcal
