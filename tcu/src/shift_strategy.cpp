#include "amtcal/tcu/shift_strategy.hpp"

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/lookup_table.hpp"
#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint16_t kMsMax = 0xFFFFU;

uint32_t gear_number(Gear g) { return static_cast<uint32_t>(static_cast<uint8_t>(g)); }

float engine_rpm(uint32_t gear, float vehicle_speed_kmh) {
  return input_speed_rpm_in_gear(forward_gear(gear), vehicle_speed_kmh);
}

uint32_t mode_index(DrivingMode m) {
  const uint32_t i = static_cast<uint32_t>(static_cast<uint8_t>(m));
  return (i < kDrivingModeCount) ? i : 1U;  // unknown: middle
}

/// Upshift speed from gear g (1..4).
float upshift_line_kmh(const ShiftStrategyParams& p, uint32_t mode, uint32_t g, float pedal_pct) {
  return interpolate_curve(p.pedal_axis_pct, p.upshift_kmh[mode][g - 1U], pedal_pct);
}

/// Downshift speed from gear g (2..5).
float downshift_line_kmh(const ShiftStrategyParams& p, uint32_t mode, uint32_t g, float pedal_pct) {
  return interpolate_curve(p.pedal_axis_pct, p.downshift_kmh[mode][g - 2U], pedal_pct);
}

/// Gear to engage from neutral while rolling: the first gear whose upshift line is not
/// yet reached and whose engine speed is below the limit. Bounded: 5 gears.
uint32_t gear_for_speed(const ShiftStrategyParams& p, uint32_t mode, float v_kmh, float pedal_pct) {
  for (uint32_t g = 1U; g < kHighestForwardGear; ++g) {
    if ((v_kmh < upshift_line_kmh(p, mode, g, pedal_pct)) && (engine_rpm(g, v_kmh) <= p.max_engine_speed_rpm)) {
      return g;
    }
  }
  return kHighestForwardGear;
}

struct Decision {
  uint32_t gear;
  bool overspeed;
  bool refused;
};

Decision decide_forward(const ShiftStrategyState& state, const ShiftStrategyParams& p, const ShiftStrategyInputs& in,
                        uint32_t g, bool tip_up_edge, bool tip_down_edge, bool kickdown_edge) {
  const float v = in.vehicle_speed_kmh;
  const float pedal = in.accelerator_pedal_pct;
  const uint32_t mode = mode_index(in.mode);
  const bool can_go_up = (g < kHighestForwardGear) && (engine_rpm(g + 1U, v) >= p.min_engine_speed_rpm);
  const bool can_go_down = (g > 1U) && (engine_rpm(g - 1U, v) <= p.max_engine_speed_rpm);

  // Never an over-rev: this overrides dwell, inhibit and the driver.
  if ((engine_rpm(g, v) > p.max_engine_speed_rpm) && (g < kHighestForwardGear)) {
    return Decision{g + 1U, true, false};
  }
  if (!in.shift_permitted) {
    return Decision{g, false, false};
  }
  if (in.lever == SelectorLever::Manual) {
    if (tip_up_edge) {
      return can_go_up ? Decision{g + 1U, false, false} : Decision{g, false, true};
    }
    if (tip_down_edge) {
      return can_go_down ? Decision{g - 1U, false, false} : Decision{g, false, true};
    }
    // A lugging engine gets one gear down even in manual.
    if ((engine_rpm(g, v) < p.min_engine_speed_rpm) && can_go_down) {
      return Decision{g - 1U, false, false};
    }
    return Decision{g, false, false};
  }
  if (kickdown_edge) {
    // Lowest gear below the current one that keeps the engine under the kick-down speed.
    for (uint32_t k = 1U; k < g; ++k) {
      if (engine_rpm(k, v) <= p.kickdown_target_rpm) {
        return Decision{k, false, false};
      }
    }
  }
  if (state.ms_since_gear_change < p.min_dwell_ms) {
    return Decision{g, false, false};
  }
  const bool up = state.kickdown_active ? (engine_rpm(g, v) >= p.kickdown_upshift_rpm)
                                        : ((g < kHighestForwardGear) && (v >= upshift_line_kmh(p, mode, g, pedal)));
  if (up && can_go_up) {
    return Decision{g + 1U, false, false};
  }
  if ((g > 1U) && (v <= downshift_line_kmh(p, mode, g, pedal)) && can_go_down) {
    return Decision{g - 1U, false, false};
  }
  return Decision{g, false, false};
}

}  // namespace

ShiftKind shift_kind_of(Gear current, Gear target, bool power) {
  if (!is_forward_gear(current) || !is_forward_gear(target) || (current == target)) {
    return ShiftKind::None;
  }
  if (gear_number(target) > gear_number(current)) {
    return power ? ShiftKind::PowerUpshift : ShiftKind::OverrunUpshift;
  }
  return power ? ShiftKind::PowerDownshift : ShiftKind::OverrunDownshift;
}

bool shift_strategy_is_power(const ShiftStrategyParams& params, const ShiftStrategyInputs& inputs) {
  return inputs.engine_torque_valid
             ? (inputs.engine_torque_Nm > params.power_torque_threshold_Nm)
             : (finite_or(inputs.accelerator_pedal_pct, 0.0F) > params.power_pedal_threshold_pct);
}

void shift_strategy_init(ShiftStrategyState& state) {
  state.target_gear = Gear::Neutral;
  state.last_current_gear = Gear::Neutral;
  state.ms_since_gear_change = 0U;
  state.kickdown_active = false;
  state.tip_up_previous = false;
  state.tip_down_previous = false;
}

ShiftStrategyOutput shift_strategy_step(ShiftStrategyState& state, const ShiftStrategyParams& params,
                                        const ShiftStrategyInputs& inputs) {
  ShiftStrategyInputs in = inputs;
  in.vehicle_speed_kmh = abs_f(finite_or(inputs.vehicle_speed_kmh, 0.0F));
  in.accelerator_pedal_pct = clamp(finite_or(inputs.accelerator_pedal_pct, 0.0F), 0.0F, 100.0F);

  if (in.current_gear != state.last_current_gear) {
    state.last_current_gear = in.current_gear;
    state.ms_since_gear_change = 0U;
  } else if (state.ms_since_gear_change < kMsMax) {
    ++state.ms_since_gear_change;
  }
  const bool tip_up_edge = in.tip_up && !state.tip_up_previous;
  const bool tip_down_edge = in.tip_down && !state.tip_down_previous;
  state.tip_up_previous = in.tip_up;
  state.tip_down_previous = in.tip_down;
  const bool kickdown_before = state.kickdown_active;
  if (in.accelerator_pedal_pct >= params.kickdown_on_pct) {
    state.kickdown_active = true;
  } else if (in.accelerator_pedal_pct < params.kickdown_off_pct) {
    state.kickdown_active = false;
  } else {
    // between the thresholds: keep
  }
  const bool kickdown_edge = state.kickdown_active && !kickdown_before;

  ShiftStrategyOutput out{state.target_gear, ShiftKind::None, state.kickdown_active, false, false};
  if (!in.shift_in_progress) {
    const bool drive = (in.lever == SelectorLever::Drive) || (in.lever == SelectorLever::Manual);
    if (in.lever == SelectorLever::Reverse) {
      out.target_gear = (in.vehicle_speed_kmh <= params.reverse_max_speed_kmh) ? Gear::Reverse : Gear::Neutral;
    } else if (!drive) {
      out.target_gear = Gear::Neutral;
    } else if (!is_forward_gear(in.current_gear)) {
      const uint32_t g =
          (in.vehicle_speed_kmh <= params.launch_max_speed_kmh)
              ? 1U
              : gear_for_speed(params, mode_index(in.mode), in.vehicle_speed_kmh, in.accelerator_pedal_pct);
      out.target_gear = in.shift_permitted ? forward_gear(g) : in.current_gear;
    } else {
      const Decision d =
          decide_forward(state, params, in, gear_number(in.current_gear), tip_up_edge, tip_down_edge, kickdown_edge);
      out.target_gear = forward_gear(d.gear);
      out.overspeed_upshift = d.overspeed;
      out.manual_request_refused = d.refused;
    }
    state.target_gear = out.target_gear;
  }
  out.kind = shift_kind_of(in.current_gear, out.target_gear, shift_strategy_is_power(params, in));
  return out;
}

}  // namespace tcu
}  // namespace amtcal
