// The plant's declared Jacobian structure (PlantModel::jacobian_structure, used for coloured
// difference quotients) against the dense Jacobian the integrator computes after every mode
// change, through a power upshift that visits every driveline and actuator mode of a shift:
// clutch stuck / slipping, plunger stops free / held, sleeve stages 5-0-1-2-3-4-5, torque
// intervention. A dependency missing from the declaration shows up as a violation.
#include <gtest/gtest.h>

#include <cmath>

#include "amtcal/plant/plant.hpp"

using namespace amtcal::plant;

TEST(PlantJacobian, DeclaredStructureHoldsInEveryModeOfAPowerUpshift) {
  const PlantParams p = lupo_amt_parameters();
  Plant plant(p, OperatingPoint::first_gear_driving(1650.0));
  int gear = 1;
  for (int k = 0; k < 650; ++k) {
    const double t = (k - 50) * 1e-3;  // 50 ms in 1st, then the shift
    PlantInputs in;
    in.accelerator_pedal_pct = 40.0;
    in.torque_intervention_active = t >= 0.0 && t < 0.55;
    in.engine_torque_request_Nm = t < 0.05 ? 80.0 * (1.0 - t / 0.05) : (t < 0.45 ? 0.0 : 80.0 * (t - 0.45) / 0.1);
    in.clutch_valve_voltage_V = (t > 0.02 && t < 0.38) ? 10.0 : (t >= 0.38 ? 4.3 : 0.0);
    in.pcv1_voltage_V = (t > 0.12 && t < 0.36) ? 1.2 * p.pcv1.coil_resistance_Ohm : 0.0;
    const AdvanceResult r = plant.advance(in, 1e-3);
    ASSERT_TRUE(r.ok()) << r.error().component << ": " << r.error().message;
    gear = r.outputs().engaged_gear;
  }
  EXPECT_EQ(gear, 2);
  const SolverStats s = plant.solver_stats();
  EXPECT_GT(s.reinits, 10);  // the structure was checked at every one of these
  EXPECT_EQ(s.jacobian_structure_violations, 0);
  EXPECT_GT(s.jacobian_colours, 0);
  EXPECT_LT(s.jacobian_colours, 16);  // far fewer evaluations than the 30 states
}
