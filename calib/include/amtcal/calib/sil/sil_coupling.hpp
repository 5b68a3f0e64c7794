// The one place where the two sides of the TCU/plant boundary meet (docs/ARCHITECTURE.md):
// TCU outputs -> plant inputs (duty x battery voltage, zero-order hold) and sensor
// readings -> TCU inputs (double -> float, as the TCU's I/O layer would deliver them).
#ifndef AMTCAL_CALIB_SIL_COUPLING_HPP
#define AMTCAL_CALIB_SIL_COUPLING_HPP

#include "amtcal/plant/plant_io.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal::calib {

/// Driver and road inputs that come from the scenario, not from the TCU.
struct DriverAndRoad {
  double accelerator_pedal_pct = 0.0;
  double brake_pedal_pct = 0.0;
  double road_grade_rad = 0.0;
};

/// Actuator side. The H-bridge applies duty x battery voltage to the coil; duties outside
/// [-1, 1] (or non-finite) are clamped (to 0 if non-finite) as the power stage would.
plant::PlantInputs to_plant_inputs(const tcu::TcuOutputs& out, double battery_voltage_V, const DriverAndRoad& scene);

/// Sensor side: the TCU's hard-wired inputs from the plant's sensor readings.
tcu::SensorInputs to_tcu_sensors(const plant::SensorReadings& readings);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SIL_COUPLING_HPP
