// Footprint of the actuator control alone (issue 4): one ActuatorControlState in static
// storage, stepped where the 1 ms timer interrupt would call it, with the default
// calibration in flash. Built only by the cortex-m7 preset, next to amtcal_tcu_footprint.
#include "amtcal/tcu/actuator_control.hpp"

amtcal::tcu::ActuatorControlState g_actuator_state;
amtcal::tcu::ActuatorCommand g_actuator_command;
amtcal::tcu::ActuatorMeasurements g_actuator_measurements;
amtcal::tcu::ActuatorControlOutput g_actuator_output;

namespace {
constexpr amtcal::tcu::ActuatorCalibration kCalibration = amtcal::tcu::default_actuator_calibration();
}  // namespace

int main() {
  amtcal::tcu::actuator_control_init(g_actuator_state);
  for (;;) {
    g_actuator_output =
        amtcal::tcu::actuator_control_step(g_actuator_state, kCalibration, g_actuator_command, g_actuator_measurements);
  }
}
