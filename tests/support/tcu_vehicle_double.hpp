// Kinematic test double of the vehicle around tcu_step (host code, no heap): it responds to
// the TCU's duties and switch valves and sends the bus frames the TCU expects.
//  * coils: first-order RL (5 ohm, 10 mH, Table A.2) driven by duty x battery voltage;
//  * sleeve: moves toward the pushing valve, speed proportional to the coil current above the
//    opening current (PCV1 -> +, 2nd/4th at 30 mm; PCV2 -> -, 1st/3rd/5th/R at 10 mm); at the
//    synchronization point (neutral +-3 mm) it is blocked until the synchronizer has brought
//    n1 to the new gear's speed (at a rate proportional to the push), end stops at +-10 mm;
//  * gate: first-order (15 ms) towards the gate of SV1/SV2 (R 5, 1/2 10, 3/4 15, 5 20 mm);
//  * clutch: travel speed proportional to the valve current above the hold current;
//  * engine: locked to n1 with the clutch closed, pulled towards n1 while slipping, towards
//    idle when open; its CAN torque follows the TCU's request with a 40 ms lag;
//  * vehicle: accelerates with the pedal while the clutch transmits, brakes with the brake.
#ifndef AMTCAL_TESTS_SUPPORT_TCU_VEHICLE_DOUBLE_HPP
#define AMTCAL_TESTS_SUPPORT_TCU_VEHICLE_DOUBLE_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/tcu.hpp"
#include "vehicle_bus.hpp"

namespace amtcal {
namespace tcu {
namespace testing_support {

struct TcuVehicleDouble {
  // Scenario
  float pedal_pct = 30.0F;
  bool brake = false;
  SelectorLever lever = SelectorLever::Drive;
  DrivingMode mode = DrivingMode::Middle;
  float accel_kmh_s = 8.0F;   ///< with the clutch transmitting and pedal pressed
  float coast_kmh_s = -6.0F;  ///< pedal released
  float battery_V = 13.5F;
  // State
  float i_pcv1_A = 0.0F, i_pcv2_A = 0.0F, i_clutch_A = 0.0F;
  float sleeve_mm = 20.0F, gate_mm = 10.0F, clutch_mm = 0.0F;
  float n_e_rpm = 800.0F, n1_rpm = 0.0F, v_kmh = 0.0F, engine_torque_Nm = 0.0F;
  uint32_t ms = 0U;
  VehicleBus bus;
  bool blocked[kGearCount] = {};  ///< fault injection: these synchronizers never let the sleeve through

  float n2_rpm() const { return input_speed_rpm_in_gear(Gear::First, v_kmh) / gear_ratio(Gear::First); }

  /// Gear the sleeve physically engages (end position reached in the gate it sits in).
  Gear engaged() const {
    const bool up = sleeve_mm > 27.0F, down = sleeve_mm < 13.0F;
    if (!up && !down) return Gear::Neutral;
    if (std::fabs(gate_mm - 10.0F) < 2.0F) return up ? Gear::Second : Gear::First;
    if (std::fabs(gate_mm - 15.0F) < 2.0F) return up ? Gear::Fourth : Gear::Third;
    if (std::fabs(gate_mm - 20.0F) < 2.0F) return down ? Gear::Fifth : Gear::Neutral;
    if (std::fabs(gate_mm - 5.0F) < 2.0F) return down ? Gear::Reverse : Gear::Neutral;
    return Gear::Neutral;
  }
  Gear gear_of_side(bool up) const {
    if (std::fabs(gate_mm - 10.0F) < 2.0F) return up ? Gear::Second : Gear::First;
    if (std::fabs(gate_mm - 15.0F) < 2.0F) return up ? Gear::Fourth : Gear::Third;
    if (std::fabs(gate_mm - 20.0F) < 2.0F) return up ? Gear::Neutral : Gear::Fifth;
    return up ? Gear::Neutral : Gear::Reverse;
  }

  TcuInputs inputs() {
    TcuInputs in{};
    in.sensors = SensorInputs{sleeve_mm, gate_mm,  clutch_mm, n_e_rpm,    n1_rpm,    n2_rpm(),
                              40.0F,     i_pcv1_A, i_pcv2_A,  i_clutch_A, battery_V, 0.0F};
    in.driver = DriverInputs{lever, mode, false, false};
    in.rx_frame_count = bus.fill(
        ms, VehicleBus::Signals{n_e_rpm, engine_torque_Nm, pedal_pct, n2_rpm() / kFinalDriveRatio, brake, lever, mode},
        in.rx_frames);
    in.step_overrun = false;
    return in;
  }

  void advance(const TcuOutputs& out) {
    ++ms;
    const float dt = 0.001F, tau = 0.01F / 5.0F;
    auto coil = [&](float& i, float duty) { i += (duty * battery_V / 5.0F - i) * dt / tau; };
    coil(i_pcv1_A, out.pcv1_duty);
    coil(i_pcv2_A, out.pcv2_duty);
    coil(i_clutch_A, out.clutch_valve_duty);
    // Gate cylinder.
    const float gate_target = out.sv1_on ? (out.sv2_on ? 15.0F : 5.0F) : (out.sv2_on ? 20.0F : 10.0F);
    gate_mm += (gate_target - gate_mm) * dt / 0.015F;
    // Sleeve: push = PCV1 (+) minus PCV2 (-), above the opening current 0.6 A.
    const float push = std::max(i_pcv1_A - 0.6F, 0.0F) - std::max(i_pcv2_A - 0.6F, 0.0F);
    float next = std::clamp(sleeve_mm + 0.12F * push, 10.0F, 30.0F);
    const bool up = next > 20.0F;
    const Gear g = gear_of_side(up);
    if (g != Gear::Neutral && std::fabs(next - 20.0F) > 3.0F && std::fabs(sleeve_mm - 20.0F) <= 3.0F + 1e-3F) {
      // Blocking ring: n1 is synchronized to n2 * i first (rate ~ push).
      const float n1_target = n2_rpm() * gear_ratio(g);
      const float rate = 12.0F * std::fabs(push);
      if (blocked[static_cast<uint32_t>(g)]) {
        next = 20.0F + (up ? 3.0F : -3.0F);
      } else if (std::fabs(n1_target - n1_rpm) > 15.0F) {
        n1_rpm += std::clamp(n1_target - n1_rpm, -rate, rate);
        next = 20.0F + (up ? 3.0F : -3.0F);
      }
    }
    sleeve_mm = next;
    // Clutch travel.
    clutch_mm = std::clamp(clutch_mm + 0.25F * (i_clutch_A - 1.0F), 0.0F, 8.5F);
    const float engagement = std::clamp((5.5F - clutch_mm) / 5.5F, 0.0F, 1.0F);  // 0 open .. 1 closed
    // Driveline.
    const Gear eg = engaged();
    if (eg != Gear::Neutral) n1_rpm = n2_rpm() * gear_ratio(eg);
    const bool locked = clutch_mm <= 0.3F;
    if (eg == Gear::Neutral && locked) n1_rpm = n_e_rpm;
    // Engine: locked, slipping (pulled to n1, or n1 to it in neutral) or free (idle / pedal).
    const float free_target =
        (pedal_pct > 3.0F && !out.torque_intervention_active) ? 1200.0F + 20.0F * pedal_pct : 800.0F;
    if (locked && eg != Gear::Neutral) {
      n_e_rpm = std::max(n1_rpm, 0.0F);
    } else {
      const float pull = 6.0F * engagement;
      n_e_rpm += std::clamp(free_target - n_e_rpm, -3.0F, 8.0F);  // idle governor / pedal
      if (eg != Gear::Neutral) n_e_rpm += std::clamp(n1_rpm - n_e_rpm, -pull, pull);
    }
    // Engine torque on CAN follows the request during an intervention.
    const float demand = 1.5F * pedal_pct;
    const float target = out.torque_intervention_active ? std::min(out.engine_torque_request_Nm, demand) : demand;
    engine_torque_Nm += (target - engine_torque_Nm) * dt / 0.040F;
    // Vehicle.
    float a = coast_kmh_s;
    if (pedal_pct > 3.0F && eg != Gear::Neutral && eg != Gear::Reverse) a = accel_kmh_s * engagement;
    if (pedal_pct <= 3.0F && eg != Gear::Neutral && !brake && engagement > 0.0F && v_kmh < 4.0F)
      a = 2.0F * engagement;  // creep
    if (brake) a = -20.0F;
    v_kmh = std::max(0.0F, v_kmh + a * dt);
  }

  TcuOutputs step(TcuState& st, const TcuCalibration& cal) {
    const TcuOutputs out = tcu_step(st, cal, inputs());
    advance(out);
    return out;
  }
};

}  // namespace testing_support
}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TESTS_SUPPORT_TCU_VEHICLE_DOUBLE_HPP
