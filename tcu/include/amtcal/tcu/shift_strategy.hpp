// Driving strategy (thesis Fig. 1.5, top layer): the target gear from vehicle speed,
// accelerator pedal and driving mode, and the kind of shift it leads to.
//
// * Automatic (lever D): per mode (comfort / middle / sport) one upshift line per gear pair
//   1-2 .. 4-5 and one downshift line per pair, each a curve vehicle speed [km/h] over pedal
//   [%] (lookup_table.hpp). Every downshift line lies below its upshift line (hysteresis),
//   and after a gear change no further automatic shift follows for min_dwell_ms, so a
//   constant speed on a line cannot make the gears hunt.
// * Kick-down: the pedal crossing kickdown_on_pct drops straight to the lowest gear whose
//   engine speed stays below kickdown_target_rpm (several gears at once); while it is held,
//   upshifts wait for kickdown_upshift_rpm.
// * Manual (lever M): tip up / tip down edges shift one gear, refused when the new gear
//   would over- or under-speed the engine; a lugging engine still gets a downshift.
// * Guards in every mode: no shift into a gear whose engine speed at the present vehicle
//   speed would exceed max_engine_speed_rpm or (upshifts) fall below min_engine_speed_rpm;
//   if the engine exceeds max_engine_speed_rpm in the current gear, an upshift is requested
//   even when shifting is otherwise not permitted (never an over-rev).
// * Reverse only below reverse_max_speed_kmh; P and N give neutral.
#ifndef AMTCAL_TCU_SHIFT_STRATEGY_HPP
#define AMTCAL_TCU_SHIFT_STRATEGY_HPP

#include <cstdint>

#include "amtcal/tcu/shift_kind.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

constexpr uint32_t kShiftLinePairs = 4U;   ///< 1-2, 2-3, 3-4, 4-5
constexpr uint32_t kShiftLinePoints = 6U;  ///< pedal breakpoints

/// The four shift kinds of the thesis (§4.3 of SPEC): power/overrun x up/down. None for
/// no change and for changes that involve neutral or reverse (engage / disengage).

struct ShiftStrategyParams {
  float pedal_axis_pct[kShiftLinePoints];
  /// [mode][pair][pedal]: upshift from gear pair+1 to pair+2 at or above this speed.
  float upshift_kmh[kDrivingModeCount][kShiftLinePairs][kShiftLinePoints];
  /// [mode][pair][pedal]: downshift from gear pair+2 to pair+1 at or below this speed.
  float downshift_kmh[kDrivingModeCount][kShiftLinePairs][kShiftLinePoints];
  float max_engine_speed_rpm;       ///< over-speed limit of any target gear
  float min_engine_speed_rpm;       ///< under-speed limit of an upshift target
  float kickdown_on_pct;            ///< pedal that activates kick-down
  float kickdown_off_pct;           ///< pedal below which kick-down ends (hysteresis)
  float kickdown_target_rpm;        ///< kick-down picks the lowest gear at or below this
  float kickdown_upshift_rpm;       ///< upshift speed while kick-down is held
  float power_torque_threshold_Nm;  ///< engine torque above: power shift, else overrun
  float power_pedal_threshold_pct;  ///< used instead of torque when the torque is invalid
  float reverse_max_speed_kmh;      ///< reverse is engaged only below this speed
  float launch_max_speed_kmh;       ///< from neutral, 1st is chosen below this speed
  uint16_t min_dwell_ms;            ///< minimum time between automatic shifts
};

/// Default lines: engine-speed targets per mode and pedal, converted to vehicle speed with
/// the ratios of gear_ratios.hpp (the targets are listed in the function body).
constexpr ShiftStrategyParams default_shift_strategy_params() {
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

struct ShiftStrategyInputs {
  float vehicle_speed_kmh;      ///< from the output shaft speed (gear_ratios.hpp)
  float accelerator_pedal_pct;  ///< 0..100
  float engine_torque_Nm;
  bool engine_torque_valid;
  SelectorLever lever;
  DrivingMode mode;
  bool tip_up;  ///< level; the edge is detected here
  bool tip_down;
  Gear current_gear;       ///< engaged gear (from the gear-shift state machine)
  bool shift_in_progress;  ///< target is frozen while a shift runs
  bool shift_permitted;    ///< false: hold the gear (fault reaction, pressure low)
};

struct ShiftStrategyOutput {
  Gear target_gear;
  ShiftKind kind;  ///< of current_gear -> target_gear
  bool kickdown_active;
  bool overspeed_upshift;       ///< target raised to protect the engine
  bool manual_request_refused;  ///< a tip edge was refused by the speed guards
};

struct ShiftStrategyState {
  Gear target_gear;
  Gear last_current_gear;
  uint16_t ms_since_gear_change;  ///< saturating
  bool kickdown_active;
  bool tip_up_previous;
  bool tip_down_previous;
};

void shift_strategy_init(ShiftStrategyState& state);

ShiftStrategyOutput shift_strategy_step(ShiftStrategyState& state, const ShiftStrategyParams& params,
                                        const ShiftStrategyInputs& inputs);

/// Power (engine driving) or overrun (engine braking): from the engine torque when it is
/// valid, else from the pedal.
bool shift_strategy_is_power(const ShiftStrategyParams& params, const ShiftStrategyInputs& inputs);

/// The kind of a change current -> target given the drive torque (shared with the state
/// machine and the calibration-map look-up).
ShiftKind shift_kind_of(Gear current, Gear target, bool power);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_SHIFT_STRATEGY_HPP
