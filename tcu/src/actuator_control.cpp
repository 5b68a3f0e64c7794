#include "amtcal/tcu/actuator_control.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

struct SyncDemand {
  SyncValveCurrents currents;
  TrajectoryPoint reference;
};

/// The synchronizer position loop for a target position, main valve and its direction.
SyncValveCurrents sync_position_loop(ActuatorControlState& state, const ActuatorCalibration& cal,
                                     const ActuatorMeasurements& meas, const TrajectoryPoint& ref, ValveChannel main) {
  const float direction = valve_direction(main, cal.pcv1_increases_position);
  if (cal.use_pi_baseline) {
    return sync_pi_step(state.sync_pi, cal.sync_pi, cal.asmc.valves, main, direction, meas.gear_position_mm,
                        ref.position_mm);
  }
  const AsmcInputs in{meas.gear_position_mm,
                      ref.position_mm,
                      meas.speed_diff_rad_s,
                      ref.speed_diff_rad_s,
                      ref.phase == TrajectoryPhase::Sync,
                      main,
                      direction,
                      cal.trajectory.synchronized_speed_rad_s};
  return asmc_step(state.asmc, cal.asmc, in).currents;
}

SyncDemand sync_step(ActuatorControlState& state, const ActuatorCalibration& cal, const ActuatorCommand& command,
                     const ActuatorMeasurements& meas) {
  // "Shift into neutral" has no valve or direction (Table 2.1): it means holding neutral.
  ActuatorCommand cmd = command;
  if ((cmd.sync_mode == SyncMode::Shift) && (cmd.target_gear == Gear::Neutral)) {
    cmd.sync_mode = SyncMode::Hold;
    cmd.hold_position_mm = cal.trajectory.neutral_mm;
  }
  const bool entering = cmd.sync_mode != state.last_sync_mode;
  if (entering) {
    asmc_init(state.asmc);
    sync_pi_init(state.sync_pi);
  }
  SyncDemand d{SyncValveCurrents{0.0F, 0.0F},
               TrajectoryPoint{TrajectoryPhase::Idle, meas.gear_position_mm, 0.0F, 0.0F}};
  if (cmd.sync_mode == SyncMode::Shift) {
    const ValveChannel main = main_valve_for_gear(cmd.target_gear);
    if (entering) {
      trajectory_start(state.trajectory, valve_direction(main, cal.pcv1_increases_position), meas.gear_position_mm);
    }
    // Positions from the calibration, durations of this shift from the command (the trajectory
    // unit keeps them in [kTrajectoryMinDuration_ms, kTrajectoryMaxDuration_ms]).
    TrajectoryParams shift = cal.trajectory;
    shift.t1_ms = cmd.trajectory_ms.t1_ms;
    shift.t2_ms = cmd.trajectory_ms.t2_ms;
    shift.t3_ms = cmd.trajectory_ms.t3_ms;
    d.reference = trajectory_step(state.trajectory, shift, meas.speed_diff_rad_s);
    d.currents = sync_position_loop(state, cal, meas, d.reference, main);
  } else if (cmd.sync_mode == SyncMode::Hold) {
    const float target = finite_or(cmd.hold_position_mm, cal.trajectory.neutral_mm);
    if (entering) {
      // The valve whose push moves the sleeve towards the target.
      const bool up = target >= meas.gear_position_mm;
      const bool pcv1_up = cal.pcv1_increases_position;
      state.hold_valve = (up == pcv1_up) ? ValveChannel::Pcv1 : ValveChannel::Pcv2;
    }
    trajectory_init(state.trajectory);
    d.reference = TrajectoryPoint{TrajectoryPhase::Idle, target, 0.0F, 0.0F};
    d.currents = sync_position_loop(state, cal, meas, d.reference, state.hold_valve);
  } else {
    trajectory_init(state.trajectory);
  }
  state.last_sync_mode = cmd.sync_mode;
  return d;
}

}  // namespace

void actuator_control_init(ActuatorControlState& state) {
  trajectory_init(state.trajectory);
  asmc_init(state.asmc);
  sync_pi_init(state.sync_pi);
  clutch_controller_init(state.clutch);
  current_controller_init(state.pcv1_loop);
  current_controller_init(state.pcv2_loop);
  current_controller_init(state.clutch_loop);
  state.last_sync_mode = SyncMode::Off;
  state.hold_valve = ValveChannel::Pcv2;
  state.reference = TrajectoryPoint{TrajectoryPhase::Idle, 0.0F, 0.0F, 0.0F};
}

ActuatorControlOutput actuator_control_step(ActuatorControlState& state, const ActuatorCalibration& cal,
                                            const ActuatorCommand& cmd, const ActuatorMeasurements& meas) {
  const SyncDemand sync = sync_step(state, cal, cmd, meas);
  state.reference = sync.reference;

  const ClutchInputs clutch_in{cmd.clutch_mode, meas.clutch_position_mm, cmd.clutch_target_mm, meas.clutch_slip_rpm,
                               cmd.clutch_slip_target_rpm};
  const float clutch_A = clutch_controller_step(state.clutch, cal.clutch, clutch_in);

  const CurrentControllerOutput pcv1 = current_controller_step(state.pcv1_loop, cal.pcv_current, sync.currents.pcv1_A,
                                                               meas.pcv1_current_A, meas.battery_voltage_V);
  const CurrentControllerOutput pcv2 = current_controller_step(state.pcv2_loop, cal.pcv_current, sync.currents.pcv2_A,
                                                               meas.pcv2_current_A, meas.battery_voltage_V);
  const CurrentControllerOutput clutch = current_controller_step(state.clutch_loop, cal.clutch_current, clutch_A,
                                                                 meas.clutch_valve_current_A, meas.battery_voltage_V);
  ActuatorControlOutput out{};
  out.pcv1_duty = clamp(finite_or(pcv1.duty, 0.0F), -1.0F, 1.0F);
  out.pcv2_duty = clamp(finite_or(pcv2.duty, 0.0F), -1.0F, 1.0F);
  out.clutch_valve_duty = clamp(finite_or(clutch.duty, 0.0F), -1.0F, 1.0F);
  out.pcv1_current_target_A = finite_or(sync.currents.pcv1_A, 0.0F);
  out.pcv2_current_target_A = finite_or(sync.currents.pcv2_A, 0.0F);
  out.clutch_valve_current_target_A = finite_or(clutch_A, 0.0F);
  out.phase = sync.reference.phase;
  out.position_target_mm = finite_or(sync.reference.position_mm, 0.0F);
  return out;
}

}  // namespace tcu
}  // namespace amtcal
