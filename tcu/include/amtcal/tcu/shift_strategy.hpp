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

}  // namespace tcu
}  // namespace amtcal

// struct ShiftStrategyParams and constexpr default_shift_strategy_params() (the shift lines and the
// engine speeds they come from), generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/shift_strategy_params_struct.hpp"
#include "amtcal/tcu/schema/strategy_defaults.hpp"

namespace amtcal {
namespace tcu {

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
