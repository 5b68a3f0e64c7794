// Physics sanity of the integrated plant: energy conservation without losses, and Newton's
// second law for a constant engine torque in 1st gear, each against a calculation in the test.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plant_test_scenarios.hpp"

using namespace amtcal::plant;
using namespace amtcal::plant::testing;

namespace {
PlantParams loss_free() {
  PlantParams p = lupo_amt_parameters();
  p.driveline.losses_enabled = false;
  return p;
}

/// The engine delivering torque_Nm: full pedal, limited to it by the TCU's torque request (a limit).
PlantInputs engine_torque(double torque_Nm) {
  PlantInputs in;
  in.accelerator_pedal_pct = 100.0;
  in.torque_intervention_active = true;
  in.engine_torque_request_Nm = torque_Nm;
  return in;
}
}  // namespace

TEST(PlantPhysics, WithoutLossesTheDrivelineStoresExactlyTheEngineWork) {
  const PlantParams p = loss_free();
  Plant plant(p, OperatingPoint::first_gear_driving(1650.0));
  const double torque = 60.0;
  const PlantInputs in = engine_torque(torque);
  const double e0 = plant.driveline_energy_J();
  double work = 0.0;
  double w_prev = plant.outputs().engine_speed_rpm * kPi / 30.0;
  for (int k = 0; k < 500; ++k) {
    const AdvanceResult r = plant.advance(in, 1e-3);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const double w = r.outputs().engine_speed_rpm * kPi / 30.0;
    work += torque * 0.5 * (w + w_prev) * 1e-3;  // trapezoid of T·omega_e
    w_prev = w;
  }
  ASSERT_TRUE(plant.outputs().clutch_slipping == false);
  const double stored = plant.driveline_energy_J() - e0;
  EXPECT_GT(work, 5000.0);  // 60 N·m at ~1700 1/min for 0.5 s
  EXPECT_NEAR(stored, work, 1e-3 * work);
}

TEST(PlantPhysics, ConstantEngineTorqueInFirstAcceleratesTheVehicleAsNewtonSays) {
  const PlantParams p = loss_free();
  Plant plant(p, OperatingPoint::first_gear_driving(1650.0));
  const double torque = 60.0;
  const PlantInputs in = engine_torque(torque);
  std::vector<double> t, v;
  for (int k = 0; k < 2000; ++k) {
    const AdvanceResult r = plant.advance(in, 1e-3);
    ASSERT_TRUE(r.ok()) << r.error().message;
    t.push_back(r.outputs().time_s);
    v.push_back(r.outputs().vehicle_speed_m_s);
  }
  // Least-squares slope of v(t): the undamped shuffle oscillation averages out.
  double st = 0, sv = 0, stt = 0, stv = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    sv += v[k];
    stt += t[k] * t[k];
    stv += t[k] * v[k];
  }
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  // Independent: F = m_eq a with every rotating inertia reflected to the wheel.
  const auto& d = p.driveline;
  const double r = d.vehicle.tyre_dynamic_radius_m;
  const double i1 = 38.0 / 11.0, i0 = 60.0 / 18.0;
  const double m_eq = d.vehicle.mass_kg + (d.undriven_wheel_inertia_kg_m2 + d.driven_wheel_inertia_kg_m2) / (r * r) +
                      d.output_shaft_inertia_kg_m2 * (i0 / r) * (i0 / r) +
                      (d.engine.inertia_kg_m2 + d.clutch_disc_inertia_kg_m2 + d.input_shaft_inertia_kg_m2) *
                          (i1 * i0 / r) * (i1 * i0 / r);
  const double expected = torque * i1 * i0 / r / m_eq;
  EXPECT_NEAR(slope, expected, 0.01 * expected);
}

TEST(PlantPhysics, NeutralAtStandstillIdlesOnTheGovernor) {
  const PlantParams p = lupo_amt_parameters();
  Plant plant(p, OperatingPoint::neutral_idle_standstill());
  for (int k = 0; k < 1000; ++k) {
    const AdvanceResult r = plant.advance(PlantInputs{}, 1e-3);
    ASSERT_TRUE(r.ok()) << r.error().message;
  }
  const PlantOutputs& o = plant.outputs();
  // Idle about 600 1/min (thesis §6.2.2), held by the governor against drag; nothing moves.
  EXPECT_NEAR(o.engine_speed_rpm, p.driveline.engine.idle_speed_rpm, 10.0);
  EXPECT_NEAR(o.input_shaft_speed_rpm, o.engine_speed_rpm, 2.0);
  EXPECT_EQ(o.engaged_gear, 0);
  EXPECT_EQ(o.active_sync_stage, SyncStage::Free);
  EXPECT_NEAR(o.vehicle_speed_m_s, 0.0, 1e-6);
  EXPECT_NEAR(o.gear_position_mm, p.shift.sensor_neutral_mm, 1e-6);
  EXPECT_FALSE(o.clutch_slipping);
}
