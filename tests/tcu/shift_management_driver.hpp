// Test and benchmark drivers for the shift-management units: a simulated vehicle bus (the
// engine, brake and shifter ECUs sending their E2E-protected frames at their DBC cycle
// times) with sensor values of a car accelerating gently in a fixed gear, and a test double
// of the actuators for the gear-shift state machine. Host code, no heap.
#ifndef AMTCAL_TESTS_TCU_SHIFT_MANAGEMENT_DRIVER_HPP
#define AMTCAL_TESTS_TCU_SHIFT_MANAGEMENT_DRIVER_HPP

#include <cmath>
#include <cstdint>

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/shift_management.hpp"
#include "vehicle_bus.hpp"

namespace amtcal {
namespace tcu {
namespace testing_support {

struct SimulatedVehicle {
  VehicleBus bus;
  CanFrame frames[kTcuMaxRxFramesPerStep] = {};
  float vehicle_speed_kmh = 40.0F;
  float accel_kmh_per_s = 1.0F;
  float pedal_pct = 30.0F;
  float engine_torque_Nm = 60.0F;
  DrivingMode mode = DrivingMode::Middle;
  Gear gear = Gear::Second;
  float pressure_bar = 40.0F;

  /// Fills in for step number ms (frames due at ms % cycle == 0).
  void inputs(uint32_t ms, ShiftManagementInputs& in) {
    vehicle_speed_kmh += accel_kmh_per_s * kStepTime_s;
    // n2 follows the vehicle whatever the gear; n1 = n2 * ratio (0 in neutral).
    const float n2 = input_speed_rpm_in_gear(Gear::First, vehicle_speed_kmh) / gear_ratio(Gear::First);
    const float n1 = n2 * gear_ratio(gear);
    const float wheel_rpm = n2 / kFinalDriveRatio;
    in.rx_frame_count = bus.fill(
        ms, VehicleBus::Signals{n1, engine_torque_Nm, pedal_pct, wheel_rpm, false, SelectorLever::Drive, mode}, frames);
    in.rx_frames = frames;
    in.sensors = SensorInputs{
        is_forward_gear(gear) ? 31.0F : 20.0F, 15.0F, 0.0F, n1, n1, n2, pressure_bar, 0.0F, 0.0F, 0.0F, 13.5F, 0.3F};
    in.sensor_value_replaced = false;
    in.hardwired_driver = DriverInputs{SelectorLever::Drive, mode, false, false};
    in.engaged_gear = gear;
    in.shift_active = false;
    in.shift_elapsed_ms = 0U;
    in.shift_finished = false;
    in.shift_timed_out = false;
    in.shift_state = 0U;
    for (uint32_t k = 0U; k < kValveCount; ++k) {
      in.valve_command_A[k] = 0.0F;
    }
    in.engine_torque_request_Nm = 0.0F;
    in.torque_intervention_active = false;
    in.step_overrun = false;
  }
};

/// Actuators and vehicle as the machine sees them, with plausible delays: the engine
/// follows a torque request in 40 ms, the clutch moves 0.1 mm/ms, the sleeve leaves a gear in
/// 30 ms, the gate cylinder needs 50 ms after a switch-valve change, the trajectory
/// (t1 + t2 + t3 = 300 ms) engages the gear, engine and input shaft synchronize 100 ms after
/// the clutch closed.
struct ActuatorDouble {
  Gear sleeve = Gear::First;
  Gear sleeve_goal = Gear::First;
  int sleeve_ms = 0;
  bool trajectory_running = false;
  float clutch_mm = 0.0F;
  int torque_ms = 0;
  bool sv1 = false, sv2 = false;
  bool gate_sv1 = false, gate_sv2 = false;  // where the gate cylinder is
  int gate_ms = 0;
  int closed_ms = 0;
  bool unreachable[kGearCount] = {};  // fault injection: synchronizer of these gears never engages
  bool jam_when_blocked = false;      // ... and the sleeve then sticks between neutral and the gear
  bool limbo = false;
  bool gate_sensor_broken = false;

  ShiftFeedback feedback() const {
    return ShiftFeedback{torque_ms >= 40,
                         clutch_mm >= 7.9F,
                         clutch_mm <= 0.05F,
                         closed_ms >= 100,
                         sleeve == Gear::Neutral && !limbo,
                         !gate_sensor_broken && gate_sv1 == sv1 && gate_sv2 == sv2,
                         sleeve == sleeve_goal && sleeve != Gear::Neutral && !trajectory_running && !limbo};
  }
  void update(const ShiftActuatorCommand& c) {
    torque_ms = c.torque_intervention_active ? torque_ms + 1 : 0;
    clutch_mm += (c.clutch_target_mm > clutch_mm) ? 0.1F : ((c.clutch_target_mm < clutch_mm) ? -0.1F : 0.0F);
    if (std::fabs(clutch_mm - c.clutch_target_mm) < 0.05F) clutch_mm = c.clutch_target_mm;
    closed_ms = (clutch_mm <= 0.05F) ? closed_ms + 1 : 0;
    if (c.sv1_on != sv1 || c.sv2_on != sv2) {
      sv1 = c.sv1_on;
      sv2 = c.sv2_on;
      gate_ms = 0;
    }
    if (++gate_ms >= 50) {
      gate_sv1 = sv1;
      gate_sv2 = sv2;
    }
    if (c.sleeve_target_gear == Gear::Neutral && sleeve != Gear::Neutral) {
      if (++sleeve_ms >= 30) {
        sleeve = Gear::Neutral;
        sleeve_ms = 0;
      }
    }
    if (c.sleeve_trajectory_start) {
      sleeve_goal = c.sleeve_target_gear;
      trajectory_running = true;
      sleeve_ms = 0;
    }
    if (trajectory_running && ++sleeve_ms >= 300) {
      trajectory_running = false;
      if (!unreachable[static_cast<uint32_t>(sleeve_goal)]) {
        sleeve = sleeve_goal;
      } else if (jam_when_blocked) {
        limbo = true;
      }
    }
  }
};

}  // namespace testing_support
}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TESTS_TCU_SHIFT_MANAGEMENT_DRIVER_HPP
