// Operating points and inputs shared by the integrated plant tests.
#ifndef AMTCAL_TESTS_PLANT_PLANT_TEST_SCENARIOS_HPP
#define AMTCAL_TESTS_PLANT_PLANT_TEST_SCENARIOS_HPP

#include "amtcal/plant/constants.hpp"
#include "amtcal/plant/plant.hpp"

namespace amtcal::plant::testing {

/// Bench test of §6.2.1: neutral, clutch open, input shaft at the 1st-gear speed of 1660 1/min,
/// load motor holding 1660/3.455/3.33 ≈ 144 1/min at the wheels.
inline OperatingPoint bench_neutral_before_second(const PlantParams& p) {
  OperatingPoint op;
  op.gear = 0;
  op.engine_speed_rpm = 1660.0;
  op.clutch_closed = false;
  op.input_shaft_speed_rpm = 1658.0;
  op.vehicle_speed_m_s = 144.0 * kPi / 30.0 * p.driveline.vehicle.tyre_dynamic_radius_m;
  op.output_speed_held = true;
  return op;
}

/// Clutch held open (valve towards supply), PCV1 at a constant current (voltage = R i).
inline PlantInputs constant_pcv1_current(const PlantParams& p, double current_A) {
  PlantInputs in;
  in.clutch_valve_voltage_V = 10.0;
  in.pcv1_voltage_V = current_A * p.pcv1.coil_resistance_Ohm;
  return in;
}

}  // namespace amtcal::plant::testing

#endif  // AMTCAL_TESTS_PLANT_PLANT_TEST_SCENARIOS_HPP
