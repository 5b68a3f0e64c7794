#include "amtcal/calib/sil/sil_coupling.hpp"

#include <algorithm>
#include <cmath>

namespace amtcal::calib {
namespace {

double bridge_voltage_V(float duty, double battery_voltage_V) {
  const double d = std::isfinite(duty) ? std::clamp(static_cast<double>(duty), -1.0, 1.0) : 0.0;
  return d * battery_voltage_V;
}

}  // namespace

plant::PlantInputs to_plant_inputs(const tcu::TcuOutputs& out, double battery_voltage_V, const DriverAndRoad& scene) {
  plant::PlantInputs in;
  in.pcv1_voltage_V = bridge_voltage_V(out.pcv1_duty, battery_voltage_V);
  in.pcv2_voltage_V = bridge_voltage_V(out.pcv2_duty, battery_voltage_V);
  in.clutch_valve_voltage_V = bridge_voltage_V(out.clutch_valve_duty, battery_voltage_V);
  in.sv1_on = out.sv1_on;
  in.sv2_on = out.sv2_on;
  in.engine_torque_request_Nm = static_cast<double>(out.engine_torque_request_Nm);
  in.torque_intervention_active = out.torque_intervention_active;
  in.accelerator_pedal_pct = scene.accelerator_pedal_pct;
  in.brake_pedal_pct = scene.brake_pedal_pct;
  in.road_grade_rad = scene.road_grade_rad;
  return in;
}

tcu::SensorInputs to_tcu_sensors(const plant::SensorReadings& r) {
  const auto f = [](double v) { return static_cast<float>(v); };
  return tcu::SensorInputs{f(r.gear_position_mm),         f(r.gate_position_mm),      f(r.clutch_position_mm),
                           f(r.engine_speed_rpm),         f(r.input_shaft_speed_rpm), f(r.output_shaft_speed_rpm),
                           f(r.accumulator_pressure_bar), f(r.pcv1_current_A),        f(r.pcv2_current_A),
                           f(r.clutch_valve_current_A),   f(r.battery_voltage_V),     f(r.longitudinal_accel_m_s2)};
}

}  // namespace amtcal::calib
