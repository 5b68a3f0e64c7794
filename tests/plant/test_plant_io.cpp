#include <gtest/gtest.h>

#include "amtcal/plant/plant_io.hpp"

using namespace amtcal::plant;

TEST(PlantIo, DefaultInputsLeaveEveryActuatorUnpoweredOnAFlatRoad) {
  const PlantInputs in;
  EXPECT_EQ(in.pcv1_voltage_V, 0.0);
  EXPECT_EQ(in.pcv2_voltage_V, 0.0);
  EXPECT_EQ(in.clutch_valve_voltage_V, 0.0);
  EXPECT_FALSE(in.sv1_on);
  EXPECT_FALSE(in.sv2_on);
  EXPECT_FALSE(in.torque_intervention_active);
  EXPECT_EQ(in.road_grade_rad, 0.0);
}

TEST(PlantIo, SyncStagesAreNumberedAsInTheThesis) {
  // Thesis §2.1.2 numbers the stages 1..5; the CSV traces write these numbers.
  EXPECT_EQ(static_cast<int>(SyncStage::PreSynchronizing), 1);
  EXPECT_EQ(static_cast<int>(SyncStage::Locking), 2);
  EXPECT_EQ(static_cast<int>(SyncStage::Unlocking), 3);
  EXPECT_EQ(static_cast<int>(SyncStage::Meshing), 4);
  EXPECT_EQ(static_cast<int>(SyncStage::Engaged), 5);
}
