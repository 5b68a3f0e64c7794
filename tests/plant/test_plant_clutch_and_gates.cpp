// Integrated plant: clutch actuator opening and closing the clutch with stick/slip events, and
// gate selection by the switch valves (Table 2.1) choosing which gear a PCV engages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "amtcal/plant/clutch_characteristics.hpp"
#include "plant_test_scenarios.hpp"

using namespace amtcal::plant;
using namespace amtcal::plant::testing;

TEST(PlantClutch, ValveOpensTheClutchToSlipAndClosingItSticksAgain) {
  const PlantParams p = lupo_amt_parameters();
  Plant plant(p, OperatingPoint::first_gear_driving(1650.0));
  const double closed_capacity = clutch_capacity_Nm(p.clutch, clutch_clamp_force_N(p.clutch, 0.0));
  EXPECT_NEAR(plant.outputs().clutch_capacity_Nm, closed_capacity, 0.01 * closed_capacity);
  EXPECT_FALSE(plant.outputs().clutch_slipping);

  PlantInputs in;
  in.accelerator_pedal_pct = 20.0;
  in.clutch_valve_voltage_V = 10.0;  // valve towards supply: the piston pushes the fork
  const long roots_before = plant.solver_stats().roots_found;
  for (int k = 0; k < 150; ++k) ASSERT_TRUE(plant.advance(in, 1e-3).ok());
  const PlantOutputs open = plant.outputs();
  EXPECT_TRUE(open.clutch_slipping);
  EXPECT_GT(open.clutch_position_mm, 1e3 * clutch_kiss_point_travel_m(p.clutch));  // past the kiss point
  EXPECT_EQ(open.clutch_capacity_Nm, 0.0);
  EXPECT_GT(open.clutch_pressure_bar, 10.0);
  EXPECT_GT(plant.solver_stats().roots_found, roots_before);  // stick -> slip was an event

  in.clutch_valve_voltage_V = 0.0;  // release port open: the disk spring closes the clutch
  bool stuck_again = false;
  for (int k = 0; k < 600 && !stuck_again; ++k) {
    const AdvanceResult r = plant.advance(in, 1e-3);
    ASSERT_TRUE(r.ok()) << r.error().message;
    stuck_again = !r.outputs().clutch_slipping;
  }
  ASSERT_TRUE(stuck_again);
  // Stuck: engine and input shaft turn together, apart from the torsion damper's twist rate
  // (its soft stage rings when the shuffle reverses the load), which averages out.
  double mean_difference_rpm = 0.0;
  for (int k = 0; k < 400; ++k) {
    const AdvanceResult r = plant.advance(in, 1e-3);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_FALSE(r.outputs().clutch_slipping);
    mean_difference_rpm += (r.outputs().engine_speed_rpm - r.outputs().input_shaft_speed_rpm) / 400.0;
  }
  EXPECT_NEAR(mean_difference_rpm, 0.0, 3.0);
  EXPECT_LT(plant.outputs().clutch_position_mm, 0.2);
  EXPECT_NEAR(plant.outputs().clutch_capacity_Nm, closed_capacity, 0.05 * closed_capacity);
}

TEST(PlantClutch, AnOpenClutchDecouplesEngineAndInputShaftWhateverTheirSpeeds) {
  // Plate lifted off: capacity nil (eq. 2.13), so the input shaft runs down the same way whether
  // the engine turns at exactly its speed (the speeds cross at once and then run side by side) or
  // far above it, and the clutch stays Open: no slip direction, no stick/slip events.
  const PlantParams p = lupo_amt_parameters();
  OperatingPoint equal = bench_neutral_before_second(p);
  equal.output_speed_held = false;
  equal.engine_speed_rpm = equal.input_shaft_speed_rpm;
  OperatingPoint apart = equal;
  apart.engine_speed_rpm = 2500.0;
  Plant a(p, equal);
  Plant b(p, apart);
  ASSERT_EQ(a.modes().driveline.clutch, ClutchMode::Open);
  ASSERT_EQ(b.modes().driveline.clutch, ClutchMode::Open);
  const PlantInputs in = constant_pcv1_current(p, 0.0);
  const long roots_a = a.solver_stats().roots_found;
  double largest_difference_rpm = 0.0;
  for (int k = 0; k < 300; ++k) {
    const AdvanceResult ra = a.advance(in, 1e-3);
    const AdvanceResult rb = b.advance(in, 1e-3);
    ASSERT_TRUE(ra.ok()) << ra.error().message;
    ASSERT_TRUE(rb.ok()) << rb.error().message;
    ASSERT_EQ(a.modes().driveline.clutch, ClutchMode::Open) << k << " ms";
    ASSERT_EQ(b.modes().driveline.clutch, ClutchMode::Open) << k << " ms";
    largest_difference_rpm = std::max(
        largest_difference_rpm, std::abs(ra.outputs().input_shaft_speed_rpm - rb.outputs().input_shaft_speed_rpm));
  }
  EXPECT_EQ(a.outputs().clutch_capacity_Nm, 0.0);
  // Only the integration error (rtol 1e-4 of ~1650 1/min) separates the two runs.
  EXPECT_LT(largest_difference_rpm, 0.2);
  EXPECT_LT(a.outputs().input_shaft_speed_rpm, equal.input_shaft_speed_rpm);  // drag runs it down
  EXPECT_EQ(a.solver_stats().roots_found, roots_a);                           // no mode change at all
}

TEST(PlantGates, SwitchValvesSelectTheGateOfTable2_1) {
  const PlantParams p = lupo_amt_parameters();
  struct Case {
    bool sv1, sv2;
    Gate gate;
    int pcv;  // 1 or 2
    int gear;
  };
  const Case cases[] = {{true, true, Gate::G34, 2, 3}, {true, true, Gate::G34, 1, 4}, {false, true, Gate::G5, 2, 5}};
  for (const Case& c : cases) {
    Plant plant(p, bench_neutral_before_second(p));
    PlantInputs in;
    in.clutch_valve_voltage_V = 10.0;
    in.sv1_on = c.sv1;
    in.sv2_on = c.sv2;
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(plant.advance(in, 1e-3).ok());
    EXPECT_NEAR(plant.outputs().gate_position_mm, 1e3 * p.gate.gate_position_m[static_cast<std::size_t>(c.gate)], 0.1);
    EXPECT_EQ(plant.modes().gate, c.gate);
    (c.pcv == 1 ? in.pcv1_voltage_V : in.pcv2_voltage_V) = 1.5 * p.pcv1.coil_resistance_Ohm;
    for (int k = 0; k < 300; ++k) {
      const AdvanceResult r = plant.advance(in, 1e-3);
      ASSERT_TRUE(r.ok()) << r.error().message;
    }
    EXPECT_EQ(plant.outputs().engaged_gear, c.gear);
    // The input shaft now turns with the held output through that gear.
    const double ratio = gear_ratio(p.gearbox, c.gear);
    EXPECT_NEAR(plant.outputs().input_shaft_speed_rpm, 144.0 * 60.0 / 18.0 * ratio, 0.02 * 144.0 * 60.0 / 18.0 * ratio)
        << "gear " << c.gear;
  }
}

TEST(PlantGates, EveryGateChangeInNeutralEndsInTheSelectedGateWhicheverWayTheCylinderMoves) {
  // The gate changes where the cylinder crosses the midpoint between two gates; there the two
  // are equally near. The change must go to the gate it moves towards, up (1/2 -> 3/4 -> 5)
  // and down (5 -> 3/4 -> 1/2 -> R): the downshifts 5-4 and 3-2 once stayed in the old gate.
  const PlantParams p = lupo_amt_parameters();
  struct Step {
    bool sv1, sv2;
    Gate gate;
  };
  const Step steps[] = {{true, true, Gate::G34},   {false, true, Gate::G5}, {true, true, Gate::G34},
                        {false, false, Gate::G12}, {true, false, Gate::GR}, {false, false, Gate::G12}};
  Plant plant(p, bench_neutral_before_second(p));
  PlantInputs in;
  in.clutch_valve_voltage_V = 10.0;
  for (const Step& s : steps) {
    in.sv1_on = s.sv1;
    in.sv2_on = s.sv2;
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(plant.advance(in, 1e-3).ok());
    EXPECT_NEAR(plant.outputs().gate_position_mm, 1e3 * p.gate.gate_position_m[static_cast<std::size_t>(s.gate)], 0.1);
    EXPECT_EQ(plant.modes().gate, s.gate) << "switch valves " << s.sv1 << s.sv2;
  }
}

TEST(PlantGates, TheRockerCannotLeaveTheRailOfAnEngagedGear) {
  // Interlock: with 2nd engaged the finger sits in the 1/2 rail's slot. Switch valves selecting
  // 3/4 (the TCU may switch them before the sleeve is back in neutral) leave the rocker, the gate
  // and the gear where they are; in neutral the same command moves it (test above).
  const PlantParams p = lupo_amt_parameters();
  OperatingPoint op = OperatingPoint::first_gear_driving(2000.0);
  op.gear = 2;
  Plant plant(p, op);
  ASSERT_EQ(plant.outputs().engaged_gear, 2);
  const double rocker_mm = plant.outputs().gate_position_mm;
  EXPECT_NEAR(rocker_mm, 1e3 * p.gate.gate_position_m[static_cast<std::size_t>(Gate::G12)], 1e-9);
  PlantInputs in;
  in.sv1_on = true;
  in.sv2_on = true;
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(plant.advance(in, 1e-3).ok());
  EXPECT_EQ(plant.outputs().gate_position_mm, rocker_mm);
  EXPECT_EQ(plant.modes().gate, Gate::G12);
  EXPECT_EQ(plant.outputs().engaged_gear, 2);
}

TEST(PlantGates, ScheduleOfTable2_1) {
  // SV1 / SV2 per gear (Table 2.1): 1/2 - -, 3/4 + +, 5 - +, R + -.
  EXPECT_EQ(gate_from_switch_valves(false, false), Gate::G12);
  EXPECT_EQ(gate_from_switch_valves(true, true), Gate::G34);
  EXPECT_EQ(gate_from_switch_valves(false, true), Gate::G5);
  EXPECT_EQ(gate_from_switch_valves(true, false), Gate::GR);
  // PCV1 (+ side) pushes to 2nd/4th, PCV2 (− side) to 1st/3rd/5th/R; no gear on the + side of 5/R.
  EXPECT_EQ(gear_in_gate(Gate::G12, -1), 1);
  EXPECT_EQ(gear_in_gate(Gate::G12, +1), 2);
  EXPECT_EQ(gear_in_gate(Gate::G34, -1), 3);
  EXPECT_EQ(gear_in_gate(Gate::G34, +1), 4);
  EXPECT_EQ(gear_in_gate(Gate::G5, -1), 5);
  EXPECT_EQ(gear_in_gate(Gate::G5, +1), 0);
  EXPECT_EQ(gear_in_gate(Gate::GR, -1), kReverseGear);
  EXPECT_EQ(gear_in_gate(Gate::GR, +1), 0);
  // Ratios from the tooth counts of Table A.1 match Table 2.1's rounded values.
  const GearboxParams gb;
  const double table_2_1[] = {3.455, 1.955, 1.182, 0.813, 0.642};
  for (int g = 1; g <= 5; ++g) EXPECT_NEAR(gear_ratio(gb, g), table_2_1[g - 1], 0.0006) << "gear " << g;
  EXPECT_NEAR(gear_ratio(gb, kReverseGear), 3.385, 0.0006);
  EXPECT_NEAR(gb.final_drive_ratio, 3.33, 0.004);
}
