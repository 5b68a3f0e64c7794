#include "amtcal/tcu/launch_control.hpp"

#include "amtcal/tcu/lookup_table.hpp"
#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {

void launch_init(LaunchState& state) {
  state.phase = LaunchPhase::Inactive;
  state.locked_ms = 0U;
}

namespace {

LaunchPhase next_phase(const LaunchState& state, const LaunchParams& p, const LaunchInputs& in) {
  const bool pedal = in.accelerator_pedal_pct >= p.pedal_launch_pct;
  const bool slow = in.vehicle_speed_kmh < p.launch_max_speed_kmh;
  if (!in.enabled) {
    return LaunchPhase::Inactive;
  }
  if (in.engine_speed_rpm < p.min_engine_speed_rpm) {
    return slow ? LaunchPhase::Stop : LaunchPhase::Inactive;  // never stall the engine at standstill
  }
  if (state.phase == LaunchPhase::Inactive) {
    // Arms only at low speed; faster, the clutch stays with the state machine (closed).
    if (!slow) {
      return LaunchPhase::Inactive;
    }
  } else if (state.phase == LaunchPhase::Closed) {
    // Locked up: driving normally until the car is slow again without pedal.
    if (pedal || !slow) {
      return LaunchPhase::Closed;
    }
  } else {
    // Stop, Creep, Launch: follow the driver.
  }
  if (!pedal) {
    return in.brake_pressed ? LaunchPhase::Stop : LaunchPhase::Creep;
  }
  return (state.phase == LaunchPhase::Closed) ? LaunchPhase::Closed : LaunchPhase::Launch;
}

}  // namespace

LaunchOutput launch_step(LaunchState& state, const LaunchParams& p, const LaunchInputs& in) {
  const LaunchPhase phase = next_phase(state, p, in);
  const float slip_rpm = finite_or(in.engine_speed_rpm - in.input_shaft_speed_rpm, 0.0F);
  LaunchOutput out{false, phase, ClutchMode::Off, 0.0F, 0.0F};
  if ((phase == LaunchPhase::Creep) || (phase == LaunchPhase::Launch)) {
    // Lock-up: slip below the threshold for lockup_ms closes the clutch.
    if (abs_f(slip_rpm) < p.lockup_slip_rpm) {
      if (state.locked_ms < 0xFFFFU) {
        ++state.locked_ms;
      }
    } else {
      state.locked_ms = 0U;
    }
  } else {
    state.locked_ms = 0U;
  }
  state.phase = ((state.locked_ms >= p.lockup_ms) && (phase != LaunchPhase::Stop)) ? LaunchPhase::Closed : phase;
  out.phase = state.phase;
  switch (state.phase) {
    case LaunchPhase::Stop:
      out.active = true;
      out.clutch_mode = ClutchMode::Position;
      out.clutch_target_mm = p.clutch_open_mm;
      break;
    case LaunchPhase::Creep: {
      // The engine idles; the clutch lets the input shaft come up to the creep speed.
      out.active = true;
      out.clutch_mode = ClutchMode::Slip;
      out.clutch_target_mm = p.kiss_point_mm;
      out.clutch_slip_target_rpm = clamp(in.engine_speed_rpm - p.creep_input_speed_rpm, 0.0F, in.engine_speed_rpm);
      break;
    }
    case LaunchPhase::Launch: {
      // Slip against engine speed: n_e held at the pedal's launch speed, so the clutch
      // takes the engine torque and the slip n_e,target - n1 falls to zero as n1 rises.
      const float ne_target_rpm =
          interpolate_curve(p.pedal_axis_pct, p.launch_engine_speed_rpm, in.accelerator_pedal_pct);
      out.active = true;
      out.clutch_mode = ClutchMode::Slip;
      out.clutch_target_mm = p.kiss_point_mm;
      out.clutch_slip_target_rpm = clamp(ne_target_rpm - in.input_shaft_speed_rpm, 0.0F, ne_target_rpm);
      break;
    }
    case LaunchPhase::Closed:
      out.active = true;
      out.clutch_mode = ClutchMode::Position;
      out.clutch_target_mm = 0.0F;
      break;
    case LaunchPhase::Inactive:
    default:
      break;
  }
  out.clutch_slip_target_rpm = finite_or(out.clutch_slip_target_rpm, 0.0F);
  return out;
}

}  // namespace tcu
}  // namespace amtcal
