// Clutch release-travel controller on a test plant: the proportional valve's flow moves the
// clutch piston, x' = K_q (i - i_hold) (hydraulic integrator, 8 mm travel), the coil is the
// RL of the PCV; slip mode on a plant whose slip rises with release travel above the kiss point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "actuator_test_plant.hpp"
#include "amtcal/tcu/actuator_control.hpp"

namespace {
using namespace amtcal::tcu;

struct ClutchPlant {
  amtcal_test::RlCoil coil;
  double travel_mm = 0.0;
  double hold_A = 1.0;         // flow-neutral current of the valve
  double gain_mm_s_A = 200.0;  // travel rate per A away from it
  void advance(double duty, double battery_V) {
    for (int j = 0; j < 20; ++j) {
      coil.advance(duty * battery_V, 5e-5);
      travel_mm = std::clamp(travel_mm + gain_mm_s_A * (coil.current_A - hold_A) * 5e-5, 0.0, 8.0);
    }
  }
  // Slip n_e - n1 for a launch at 1200 1/min: full slip when open (travel >= 6 mm), none when
  // closed below the kiss point at 3 mm... here slip grows with travel between 3 and 6 mm.
  double slip_rpm() const { return 1200.0 * std::clamp((travel_mm - 3.0) / 3.0, 0.0, 1.0); }
};

ActuatorMeasurements measure(const ClutchPlant& p) {
  ActuatorMeasurements m{};
  m.gear_position_mm = 20.0F;
  m.clutch_position_mm = static_cast<float>(p.travel_mm);
  m.clutch_slip_rpm = static_cast<float>(p.slip_rpm());
  m.clutch_valve_current_A = static_cast<float>(p.coil.current_A);
  m.battery_voltage_V = 13.5F;
  return m;
}

}  // namespace

TEST(ClutchController, OpensAndClosesToTravelTargets) {
  const ActuatorCalibration cal = default_actuator_calibration();
  ActuatorControlState st{};
  actuator_control_init(st);
  ClutchPlant plant;
  ActuatorCommand cmd{SyncMode::Off, Gear::Neutral, 20.0F, ClutchMode::Position, 7.0F, 0.0F, TrajectoryDurations{}};
  for (int k = 0; k < 300; ++k) {
    const ActuatorControlOutput o = actuator_control_step(st, cal, cmd, measure(plant));
    plant.advance(o.clutch_valve_duty, 13.5);
  }
  EXPECT_NEAR(plant.travel_mm, 7.0, 0.1);  // opened
  cmd.clutch_target_mm = 1.0F;
  for (int k = 0; k < 300; ++k) {
    const ActuatorControlOutput o = actuator_control_step(st, cal, cmd, measure(plant));
    plant.advance(o.clutch_valve_duty, 13.5);
  }
  EXPECT_NEAR(plant.travel_mm, 1.0, 0.1);  // closed again
}

TEST(ClutchController, LaunchSlipControlHoldsTheSlipTarget) {
  const ActuatorCalibration cal = default_actuator_calibration();
  ActuatorControlState st{};
  actuator_control_init(st);
  ClutchPlant plant;
  plant.travel_mm = 7.0;
  // Feedforward travel 4 mm (slip 400), wanted slip 600 1/min -> travel 4.5 mm.
  const ActuatorCommand cmd{SyncMode::Off, Gear::Neutral, 20.0F, ClutchMode::Slip, 4.0F, 600.0F, TrajectoryDurations{}};
  for (int k = 0; k < 1500; ++k) {
    const ActuatorControlOutput o = actuator_control_step(st, cal, cmd, measure(plant));
    plant.advance(o.clutch_valve_duty, 13.5);
  }
  EXPECT_NEAR(plant.slip_rpm(), 600.0, 30.0);
}

TEST(ClutchController, OffModeDeEnergizes) {
  const ActuatorCalibration cal = default_actuator_calibration();
  ClutchControllerState st{};
  clutch_controller_init(st);
  const ClutchInputs in{ClutchMode::Off, 3.0F, 5.0F, 0.0F, 0.0F};
  EXPECT_EQ(clutch_controller_step(st, cal.clutch, in), 0.0F);
}
