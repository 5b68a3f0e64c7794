// Telemetry with a distinct value in every field, so a swapped or dropped field shows.
#ifndef AMTCAL_TESTS_TOOLS_LCM_TEST_MESSAGES_HPP
#define AMTCAL_TESTS_TOOLS_LCM_TEST_MESSAGES_HPP

#include <vector>

#include "amtcal/plant/plant_io.hpp"

namespace amtcal::test {

inline plant::PlantOutputs distinct_plant_outputs(double time_s) {
  plant::PlantOutputs p;
  p.time_s = time_s;
  p.accumulator_pressure_bar = 48.5;
  p.pump_on = true;
  p.pcv1_current_A = 0.61;
  p.pcv2_current_A = 0.07;
  p.clutch_valve_current_A = 1.13;
  p.pcv1_pressure_bar = 21.25;
  p.pcv2_pressure_bar = 3.5;
  p.clutch_pressure_bar = 17.75;
  p.gear_position_mm = 23.125;
  p.gate_position_mm = 10.0625;
  p.shift_force_N = 812.5;
  p.engaged_gear = -1;
  p.active_sync_stage = plant::SyncStage::Locking;
  p.sync_speed_difference_rad_s = -41.3;
  p.sync_friction_torque_Nm = 19.9;
  p.clutch_position_mm = 7.7;
  p.clutch_capacity_Nm = 123.4;
  p.clutch_slipping = true;
  p.engine_speed_rpm = 1660.5;
  p.engine_torque_Nm = 88.8;
  p.input_shaft_speed_rpm = 1655.25;
  p.output_shaft_speed_rpm = 480.125;
  p.wheel_speed_rpm = 117.3;
  p.vehicle_speed_m_s = 4.44;
  p.vehicle_accel_m_s2 = 0.93;
  p.seat_accel_m_s2 = 0.87;
  return p;
}

}  // namespace amtcal::test

#endif
