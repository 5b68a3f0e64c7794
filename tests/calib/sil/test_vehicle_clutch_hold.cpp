// Root cause of an empty accumulator in the vehicle shift: the TCU's clutch position
// control on the plant's closed-centre proportional clutch valve (eq. 2.10-2.12).
//
// The valve is a flow valve: in its middle position (null current +- overlap) both ports are
// shut, so a clutch held at a constant travel needs no oil at all; only the supply's own
// leakage empties the accumulator. Clutch controller gains of c1 40 1/s, lambda 100 permille,
// W 200 permille/s, s0 100 mm/s on a 0.5 A span (the former defaults) make the sampled loop
// oscillate at ~140 Hz with +-0.55 A through both metering edges: every half period fills the
// chamber from the supply and the next dumps it to tank, ~1-2 l/min against the pump's
// 0.8 l/min, so the accumulator falls to its precharge. These tests pin that physically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "amtcal/plant/clutch_actuator.hpp"
#include "amtcal/plant/hydraulic_supply.hpp"
#include "amtcal/plant/plant.hpp"
#include "amtcal/plant/sensors.hpp"
#include "amtcal/tcu/actuator_calibration.hpp"
#include "amtcal/tcu/clutch_position_controller.hpp"
#include "amtcal/tcu/current_controller.hpp"

namespace {

using namespace amtcal;

constexpr double kBattery_V = 13.5;

TEST(VehicleClutchValve, SteadyFlowAtAGivenCurrentIsTheOrificeEquation) {
  // eq. 2.10 with the opening proportional to the current beyond the overlap, computed here.
  const plant::ClutchActuatorParams p = plant::lupo_amt_parameters().clutch_actuator;
  plant::ClutchActuatorState x;
  x.pressure_Pa = 15.0e5;
  plant::ClutchActuatorInputs u;
  u.supply_pressure_Pa = 45.0e5;
  for (const double i_A : {1.2, 1.35, 1.5}) {
    x.current_A = i_A;
    const double area = p.max_area_m2 * (i_A - p.null_current_A - p.overlap_current_A) / p.full_open_current_span_A;
    const double q = p.discharge_coefficient * area * std::sqrt(2.0 * 30.0e5 / p.fluid_density_kg_m3);
    EXPECT_NEAR(plant::clutch_valve_flow_m3_s(p, x, u), q, 1e-3 * q) << i_A;
    EXPECT_NEAR(plant::clutch_valve_supply_draw_m3_s(p, x, u), q, 1e-3 * q) << i_A;
  }
  // Release side: 0.5 A below the null current, the chamber drains to tank (gauge 0).
  x.current_A = 0.5;
  const double area = p.max_area_m2 * (0.5 - p.overlap_current_A) / p.full_open_current_span_A;
  const double q = p.discharge_coefficient * area * std::sqrt(2.0 * 15.0e5 / p.fluid_density_kg_m3);
  EXPECT_NEAR(plant::clutch_valve_flow_m3_s(p, x, u), -q, 1e-3 * q);
  EXPECT_EQ(plant::clutch_valve_supply_draw_m3_s(p, x, u), 0.0);
  // Middle position (within the overlap): neither port is open, no flow, no draw.
  for (const double i_A : {0.96, 1.0, 1.04}) {
    x.current_A = i_A;
    EXPECT_EQ(plant::clutch_valve_flow_m3_s(p, x, u), 0.0) << i_A;
    EXPECT_EQ(plant::clutch_valve_supply_draw_m3_s(p, x, u), 0.0) << i_A;
  }
}

struct HoldResult {
  double max_error_mm = 0.0;             ///< |travel - target| after settling
  double drawn_m3 = 0.0;                 ///< oil taken from the accumulator after settling
  double leakage_m3 = 0.0;               ///< the supply's own leakage over the same time
  double max_current_excursion_A = 0.0;  ///< |i - i_null| after settling
};

// The TCU's clutch position controller and clutch current loop (the code tcu_step runs) closing
// the loop over the full plant: neutral, engine idling, pump off (it stays off above 28.8 bar),
// so every pascal the accumulator loses is oil drawn by the valves or leaked.
HoldResult hold_clutch(const tcu::ActuatorCalibration& cal, double target_mm) {
  const plant::PlantParams params = plant::lupo_amt_parameters();
  plant::OperatingPoint op = plant::OperatingPoint::neutral_idle_standstill();
  op.pump_on = false;
  op.accumulator_pressure_bar = 45.0;
  plant::Plant plant(params, op);
  plant::SensorModel sensors(1, plant::SensorNoiseParams::noiseless());
  tcu::ClutchControllerState cs{};
  tcu::clutch_controller_init(cs);
  tcu::CurrentControllerState loop{};
  tcu::current_controller_init(loop);
  HoldResult r;
  constexpr int kSettle_ms = 600;
  constexpr int kHold_ms = 1000;
  double p_settled_Pa = 0.0;
  for (int k = 0; k < kSettle_ms + kHold_ms; ++k) {
    const plant::PlantOutputs o = plant.outputs();
    const plant::SensorReadings s = sensors.read(o, kBattery_V, o.time_s);
    const tcu::ClutchInputs in{tcu::ClutchMode::Position, static_cast<float>(s.clutch_position_mm),
                               static_cast<float>(target_mm), 0.0F, 0.0F};
    const float i_A = tcu::clutch_controller_step(cs, cal.clutch, in);
    const tcu::CurrentControllerOutput c = tcu::current_controller_step(
        loop, cal.clutch_current, i_A, static_cast<float>(s.clutch_valve_current_A), static_cast<float>(kBattery_V));
    if (k == kSettle_ms) p_settled_Pa = o.accumulator_pressure_bar * 1e5;
    if (k >= kSettle_ms) {
      r.max_error_mm = std::max(r.max_error_mm, std::abs(o.clutch_position_mm - target_mm));
      r.max_current_excursion_A = std::max(r.max_current_excursion_A,
                                           std::abs(o.clutch_valve_current_A - params.clutch_actuator.null_current_A));
      r.leakage_m3 += params.supply.leakage_m3_s_Pa * o.accumulator_pressure_bar * 1e5 * 1e-3;
    }
    plant::PlantInputs u;
    u.clutch_valve_voltage_V = static_cast<double>(c.duty) * kBattery_V;
    const plant::AdvanceResult a = plant.advance(u, 1e-3);
    EXPECT_TRUE(a.ok());
    if (!a.ok()) return r;
  }
  // Oil drawn = integral of the supply capacitance over the pressure lost (trapezoid, 100 steps).
  const double p_end_Pa = plant.outputs().accumulator_pressure_bar * 1e5;
  constexpr int kN = 100;
  for (int j = 0; j < kN; ++j) {
    const double pa = p_end_Pa + (p_settled_Pa - p_end_Pa) * j / kN;
    const double pb = p_end_Pa + (p_settled_Pa - p_end_Pa) * (j + 1) / kN;
    r.drawn_m3 +=
        0.5 *
        (plant::supply_capacitance_m3_Pa(params.supply, pa) + plant::supply_capacitance_m3_Pa(params.supply, pb)) *
        (pb - pa);
  }
  return r;
}

TEST(VehicleClutchHold, AHeldClutchTravelDrawsNoMoreThanTheSupplyLeakage) {
  // Travels of a shift (open, 8 mm is the state machine's clutch_open_mm) and of the launch
  // (around the kiss point, 3.5-4.5 mm).
  for (const double target_mm : {4.0, 6.0, 8.0}) {
    const HoldResult r = hold_clutch(tcu::default_actuator_calibration(), target_mm);
    EXPECT_LT(r.max_error_mm, 0.1) << target_mm;
    // Closed centre: a held travel needs no oil. Allowance: the leakage itself plus a
    // millilitre-fraction for the position corrections of the dither (0.05 cm^3).
    EXPECT_LT(r.drawn_m3, r.leakage_m3 + 0.05e-6)
        << target_mm << " mm: drawn " << r.drawn_m3 * 1e6 << " cm3, leakage " << r.leakage_m3 * 1e6 << " cm3";
    std::printf("hold %.1f mm: error %.3f mm, drawn %.4f cm3, leakage %.4f cm3, |i - i0| <= %.3f A\n", target_mm,
                r.max_error_mm, r.drawn_m3 * 1e6, r.leakage_m3 * 1e6, r.max_current_excursion_A);
  }
}

TEST(VehicleClutchHold, TheFormerGainsOscillateThroughBothMeteringEdgesAndDrainTheSupply) {
  // The same loop with the sliding-mode gains before the fix (c1 40 1/s, W 200, lambda 100,
  // s0 100; the dither stays at today's 0.02 A, so the gains alone do it): the valve current
  // swings through the supply and the release edge (beyond the overlap) and the held travel
  // costs far more than leakage.
  tcu::ActuatorCalibration cal = tcu::default_actuator_calibration();
  cal.clutch.smc.c1_per_s = 40.0F;
  cal.clutch.smc.law.lambda_pm = 100.0F;
  cal.clutch.smc.law.w_pm_s = 200.0F;
  cal.clutch.smc.law.boundary_layer = 100.0F;
  const HoldResult r = hold_clutch(cal, 4.0);
  EXPECT_GT(r.max_current_excursion_A, 0.3);
  EXPECT_GT(r.drawn_m3, 20.0 * r.leakage_m3);
  std::printf("former gains, hold 4.0 mm: drawn %.3f cm3, leakage %.4f cm3, |i - i0| <= %.3f A\n", r.drawn_m3 * 1e6,
              r.leakage_m3 * 1e6, r.max_current_excursion_A);
}

}  // namespace
