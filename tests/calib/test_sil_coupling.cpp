#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "amtcal/calib/sil/sil_coupling.hpp"
#include "amtcal/plant/gearbox.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "amtcal/plant/synchronizer.hpp"
#include "amtcal/tcu/sync_speed_difference.hpp"

using namespace amtcal;

TEST(SilCoupling, DutyTimesBatteryVoltageReachesTheCoils) {
  tcu::TcuOutputs out = tcu::safe_outputs();
  out.pcv1_duty = 0.5F;
  out.pcv2_duty = -0.25F;
  out.clutch_valve_duty = 1.0F;
  out.sv1_on = true;
  out.engine_torque_request_Nm = 40.0F;
  out.torque_intervention_active = true;
  const calib::DriverAndRoad scene{35.0, 0.0, 0.05};
  const plant::PlantInputs in = calib::to_plant_inputs(out, 13.5, scene);
  EXPECT_DOUBLE_EQ(in.pcv1_voltage_V, 6.75);
  EXPECT_DOUBLE_EQ(in.pcv2_voltage_V, -3.375);
  EXPECT_DOUBLE_EQ(in.clutch_valve_voltage_V, 13.5);
  EXPECT_TRUE(in.sv1_on);
  EXPECT_FALSE(in.sv2_on);
  EXPECT_DOUBLE_EQ(in.engine_torque_request_Nm, 40.0);
  EXPECT_TRUE(in.torque_intervention_active);
  EXPECT_DOUBLE_EQ(in.accelerator_pedal_pct, 35.0);
  EXPECT_DOUBLE_EQ(in.road_grade_rad, 0.05);
}

TEST(SilCoupling, PowerStageClampsDutyAndBlocksNaN) {
  tcu::TcuOutputs out = tcu::safe_outputs();
  out.pcv1_duty = 3.0F;
  out.pcv2_duty = std::numeric_limits<float>::quiet_NaN();
  out.clutch_valve_duty = -7.0F;
  const plant::PlantInputs in = calib::to_plant_inputs(out, 12.0, {});
  EXPECT_DOUBLE_EQ(in.pcv1_voltage_V, 12.0);
  EXPECT_DOUBLE_EQ(in.pcv2_voltage_V, 0.0);
  EXPECT_DOUBLE_EQ(in.clutch_valve_voltage_V, -12.0);
}

TEST(SilCoupling, SensorReadingsArriveInTheSameUnits) {
  plant::SensorReadings r;
  r.gear_position_mm = 21.25;
  r.engine_speed_rpm = 1660.0;
  r.output_shaft_speed_rpm = 480.0;
  r.accumulator_pressure_bar = 40.5;
  r.battery_voltage_V = 13.5;
  r.longitudinal_accel_m_s2 = -0.75;
  const tcu::SensorInputs s = calib::to_tcu_sensors(r);
  EXPECT_FLOAT_EQ(s.gear_position_mm, 21.25F);
  EXPECT_FLOAT_EQ(s.engine_speed_rpm, 1660.0F);
  EXPECT_FLOAT_EQ(s.output_shaft_speed_rpm, 480.0F);
  EXPECT_FLOAT_EQ(s.accumulator_pressure_bar, 40.5F);
  EXPECT_FLOAT_EQ(s.battery_voltage_V, 13.5F);
  EXPECT_FLOAT_EQ(s.longitudinal_accel_m_s2, -0.75F);
}

// The plant's eq. 3.4 (from its synchronizer arrangement) is the TCU's, gear by gear; the TCU's
// ratios are the printed three-decimal ones of the plant's tooth counts.
TEST(SilCoupling, PlantAndTcuComputeTheSameSpeedDifference) {
  const amtcal::plant::PlantParams p = amtcal::plant::lupo_amt_parameters();
  const std::pair<int, amtcal::tcu::Gear> gears[] = {{1, amtcal::tcu::Gear::First}, {2, amtcal::tcu::Gear::Second},
                                                     {3, amtcal::tcu::Gear::Third}, {4, amtcal::tcu::Gear::Fourth},
                                                     {5, amtcal::tcu::Gear::Fifth}, {-1, amtcal::tcu::Gear::Reverse}};
  const double rad_per_rpm = 3.14159265358979323846 / 30.0;
  for (const auto& [plant_gear, tcu_gear] : gears) {
    const double ratio = static_cast<double>(amtcal::tcu::gear_ratio(tcu_gear));
    EXPECT_NEAR(amtcal::plant::gear_ratio(p.gearbox, plant_gear), ratio, 0.5e-3 + 1e-7) << "gear " << plant_gear;
    for (const auto& [n1, n2] : {std::pair{1660.0, 480.5}, std::pair{3000.0, 2900.0}, std::pair{900.0, 1400.0}}) {
      const double plant_dw = amtcal::plant::sync_speed_difference_rad_s(
          amtcal::plant::synchronizer_of_gear(p.gearbox, plant_gear), ratio, n1 * rad_per_rpm, n2 * rad_per_rpm);
      const float tcu_dw =
          amtcal::tcu::sync_speed_difference_rad_s(tcu_gear, static_cast<float>(n1), static_cast<float>(n2));
      EXPECT_NEAR(plant_dw, tcu_dw, 2e-6 * std::abs(plant_dw) + 1e-4) << "gear " << plant_gear << " n1 " << n1;
    }
  }
}
