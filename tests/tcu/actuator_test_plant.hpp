// Host-side test plants for the actuator-control tests (not firmware): an RL valve coil and
// a synchronizer shift rod (mass, Coulomb + viscous friction, force = k (i - i0)+ per valve),
// integrated at fine sub-steps inside each 1 ms controller step, the duty held constant
// (zero-order hold) as the H-bridge would apply it.
#ifndef AMTCAL_TESTS_TCU_ACTUATOR_TEST_PLANT_HPP
#define AMTCAL_TESTS_TCU_ACTUATOR_TEST_PLANT_HPP

#include <algorithm>
#include <cmath>

namespace amtcal_test {

/// L di/dt = u - R i, solved exactly over each sub-step (u constant).
struct RlCoil {
  double inductance_H = 0.01;   // Table A.2
  double resistance_ohm = 5.0;  // SPEC §3.9
  double current_A = 0.0;

  void advance(double voltage_V, double dt_s) {
    const double i_inf = voltage_V / resistance_ohm;
    current_A = i_inf + (current_A - i_inf) * std::exp(-dt_s * resistance_ohm / inductance_H);
  }
};

/// Shift rod + sleeve: m x'' = F_valves - F_viscous - F_coulomb - F_detent, with stiction.
/// Positions in the sensor frame (mm); PCV1 pushes towards larger x.
struct SyncRodPlant {
  double mass_kg = 0.9;  // SPEC §3.9
  double coulomb_N = 15.0;
  double viscous_N_s_m = 0.0;      // optional oil throttling, none by default
  double force_gain_N_A = 600.0;   // c_m / A_slider * A_cylinder (Table A.2, SPEC §3.9)
  double opening_current_A = 0.6;  // i0 of the PCV
  double detent_peak_N = 0.0;      // optional detent around neutral (matched disturbance)
  double neutral_mm = 20.0;
  double min_mm = 9.5;  // end stops
  double max_mm = 30.5;
  double position_mm = 20.0;
  double velocity_m_s = 0.0;
  // Optional synchronizer ring (stage 2, locking): while speed_diff_rad_s != 0 the ring blocks
  // the sleeve at ring_mm (moving up) and the contact force brakes the speed difference,
  // d|dw|/dt = -sync_gain * F_contact (friction torque over inertia, eq. 2.8 lumped).
  double ring_mm = 1e9;
  double sync_gain_rad_s2_N = 0.0;
  double speed_diff_rad_s = 0.0;
  RlCoil pcv1;
  RlCoil pcv2;

  double valve_force_N() const {
    return force_gain_N_A *
           (std::max(0.0, pcv1.current_A - opening_current_A) - std::max(0.0, pcv2.current_A - opening_current_A));
  }

  double detent_N() const {
    // Detent (SPEC §3.4/3.9, peak at +-2 mm): holds the sleeve in neutral within 4 mm, then
    // pushes it towards the gear (peak at 6 mm), zero beyond 8 mm.
    const double x = position_mm - neutral_mm;
    if (std::fabs(x) >= 8.0) {
      return 0.0;
    }
    return -detent_peak_N * std::sin(x * 3.14159265358979 / 4.0);
  }

  /// One 1 ms controller period with duties held; sub_steps sub-steps.
  void advance_1ms(double duty1, double duty2, double battery_V, int sub_steps) {
    const double dt = 1e-3 / sub_steps;
    for (int k = 0; k < sub_steps; ++k) {
      pcv1.advance(duty1 * battery_V, dt);
      pcv2.advance(duty2 * battery_V, dt);
      const double f_drive = valve_force_N() + detent_N() - viscous_N_s_m * velocity_m_s;
      double accel = 0.0;
      if (std::fabs(velocity_m_s) < 1e-6 && std::fabs(f_drive) <= coulomb_N) {
        velocity_m_s = 0.0;  // sticking
      } else {
        const double dir =
            (std::fabs(velocity_m_s) >= 1e-6) ? (velocity_m_s > 0 ? 1.0 : -1.0) : (f_drive > 0 ? 1.0 : -1.0);
        accel = (f_drive - dir * coulomb_N) / mass_kg;
        const double v_new = velocity_m_s + accel * dt;
        // Friction cannot reverse the motion within a sub-step.
        velocity_m_s = (v_new * velocity_m_s < 0.0) ? 0.0 : v_new;
      }
      position_mm += velocity_m_s * dt * 1000.0;
      if (speed_diff_rad_s != 0.0 && position_mm >= ring_mm) {
        position_mm = ring_mm;  // blocked by the ring: the drive force presses it
        velocity_m_s = std::min(0.0, velocity_m_s);
        const double contact_N = std::max(0.0, f_drive);
        const double dw = sync_gain_rad_s2_N * contact_N * dt;
        speed_diff_rad_s =
            (std::fabs(speed_diff_rad_s) <= dw) ? 0.0 : speed_diff_rad_s - (speed_diff_rad_s > 0 ? dw : -dw);
      }
      if (position_mm < min_mm) {
        position_mm = min_mm;
        velocity_m_s = std::max(0.0, velocity_m_s);
      }
      if (position_mm > max_mm) {
        position_mm = max_mm;
        velocity_m_s = std::min(0.0, velocity_m_s);
      }
    }
  }
};

}  // namespace amtcal_test

#endif  // AMTCAL_TESTS_TCU_ACTUATOR_TEST_PLANT_HPP
