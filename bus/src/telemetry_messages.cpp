#include "amtcal/bus/telemetry_messages.hpp"

#include <cstdint>

namespace amtcal::bus {

amtcal_lcm::plant_state to_lcm(const plant::PlantOutputs& p) {
  amtcal_lcm::plant_state m{};
  m.utime = 0;
  m.time_s = p.time_s;
  m.accumulator_pressure_bar = p.accumulator_pressure_bar;
  m.pump_on = p.pump_on;
  m.pcv1_current_A = p.pcv1_current_A;
  m.pcv2_current_A = p.pcv2_current_A;
  m.clutch_valve_current_A = p.clutch_valve_current_A;
  m.pcv1_pressure_bar = p.pcv1_pressure_bar;
  m.pcv2_pressure_bar = p.pcv2_pressure_bar;
  m.clutch_pressure_bar = p.clutch_pressure_bar;
  m.gear_position_mm = p.gear_position_mm;
  m.gate_position_mm = p.gate_position_mm;
  m.shift_force_N = p.shift_force_N;
  m.engaged_gear = static_cast<int8_t>(p.engaged_gear);
  m.active_sync_stage = static_cast<int8_t>(p.active_sync_stage);
  m.sync_speed_difference_rad_s = p.sync_speed_difference_rad_s;
  m.sync_friction_torque_Nm = p.sync_friction_torque_Nm;
  m.clutch_position_mm = p.clutch_position_mm;
  m.clutch_capacity_Nm = p.clutch_capacity_Nm;
  m.clutch_slipping = p.clutch_slipping;
  m.engine_speed_rpm = p.engine_speed_rpm;
  m.engine_torque_Nm = p.engine_torque_Nm;
  m.input_shaft_speed_rpm = p.input_shaft_speed_rpm;
  m.output_shaft_speed_rpm = p.output_shaft_speed_rpm;
  m.wheel_speed_rpm = p.wheel_speed_rpm;
  m.vehicle_speed_m_s = p.vehicle_speed_m_s;
  m.vehicle_accel_m_s2 = p.vehicle_accel_m_s2;
  m.seat_accel_m_s2 = p.seat_accel_m_s2;
  return m;
}

plant::PlantOutputs from_lcm(const amtcal_lcm::plant_state& m) {
  plant::PlantOutputs p;
  p.time_s = m.time_s;
  p.accumulator_pressure_bar = m.accumulator_pressure_bar;
  p.pump_on = m.pump_on;
  p.pcv1_current_A = m.pcv1_current_A;
  p.pcv2_current_A = m.pcv2_current_A;
  p.clutch_valve_current_A = m.clutch_valve_current_A;
  p.pcv1_pressure_bar = m.pcv1_pressure_bar;
  p.pcv2_pressure_bar = m.pcv2_pressure_bar;
  p.clutch_pressure_bar = m.clutch_pressure_bar;
  p.gear_position_mm = m.gear_position_mm;
  p.gate_position_mm = m.gate_position_mm;
  p.shift_force_N = m.shift_force_N;
  p.engaged_gear = m.engaged_gear;
  p.active_sync_stage = static_cast<plant::SyncStage>(m.active_sync_stage);
  p.sync_speed_difference_rad_s = m.sync_speed_difference_rad_s;
  p.sync_friction_torque_Nm = m.sync_friction_torque_Nm;
  p.clutch_position_mm = m.clutch_position_mm;
  p.clutch_capacity_Nm = m.clutch_capacity_Nm;
  p.clutch_slipping = m.clutch_slipping;
  p.engine_speed_rpm = m.engine_speed_rpm;
  p.engine_torque_Nm = m.engine_torque_Nm;
  p.input_shaft_speed_rpm = m.input_shaft_speed_rpm;
  p.output_shaft_speed_rpm = m.output_shaft_speed_rpm;
  p.wheel_speed_rpm = m.wheel_speed_rpm;
  p.vehicle_speed_m_s = m.vehicle_speed_m_s;
  p.vehicle_accel_m_s2 = m.vehicle_accel_m_s2;
  p.seat_accel_m_s2 = m.seat_accel_m_s2;
  return p;
}

amtcal_lcm::tcu_state to_lcm(const tcu::TcuOutputs& o, const tcu::TcuState& s, const TcuShiftTelemetry& shift,
                             double time_s) {
  amtcal_lcm::tcu_state m{};
  m.utime = 0;
  m.time_s = time_s;
  m.step_count = static_cast<int64_t>(s.step_count);
  m.pcv1_duty = o.pcv1_duty;
  m.pcv2_duty = o.pcv2_duty;
  m.clutch_valve_duty = o.clutch_valve_duty;
  m.pcv1_current_target_A = o.pcv1_current_target_A;
  m.pcv2_current_target_A = o.pcv2_current_target_A;
  m.clutch_valve_current_target_A = o.clutch_valve_current_target_A;
  m.sv1_on = o.sv1_on;
  m.sv2_on = o.sv2_on;
  m.engine_torque_request_Nm = o.engine_torque_request_Nm;
  m.torque_intervention_active = o.torque_intervention_active;
  m.clutch_target_mm = o.clutch_target_mm;
  m.current_gear = static_cast<int8_t>(o.current_gear);
  m.target_gear = static_cast<int8_t>(o.target_gear);
  m.shift_state = static_cast<int16_t>(o.shift_state);
  m.active_dtc_count = static_cast<int16_t>(o.active_dtc_count);
  m.fault_reaction_level = static_cast<int8_t>(o.fault_reaction_level);
  m.warning_lamp = o.warning_lamp;
  m.gear_position_mm = s.conditioned.gear_position_mm;
  m.clutch_position_mm = s.conditioned.clutch_position_mm;
  m.engine_speed_rpm = s.conditioned.engine_speed_rpm;
  m.input_shaft_speed_rpm = s.conditioned.input_shaft_speed_rpm;
  m.output_shaft_speed_rpm = s.conditioned.output_shaft_speed_rpm;
  m.sync_request = shift.sync_request;
  m.gear_position_ref_valid = shift.gear_position_ref_mm.has_value();
  m.gear_position_ref_mm = shift.gear_position_ref_mm.value_or(0.0);
  return m;
}

amtcal_lcm::shift_quality to_lcm(const calib::ShiftCriteria& c) {
  amtcal_lcm::shift_quality m{};
  m.utime = 0;
  m.shift_ok = c.shift_ok;
  m.failure = c.failure;
  m.k_sign = static_cast<int8_t>(c.k_sign);
  m.t_begin_s = c.t_begin_s;
  m.t2_begin_s = c.t2_begin_s;
  m.t3_begin_s = c.t3_begin_s;
  m.t_end_s = c.t_end_s;
  m.t1_ms = c.t1_ms;
  m.t2_ms = c.t2_ms;
  m.t3_ms = c.t3_ms;
  m.tsyn_ms = c.tsyn_ms;
  m.D_m_s3 = c.D_m_s3;
  m.apos_m_s2 = c.apos_m_s2;
  m.jpos_m_s3 = c.jpos_m_s3;
  m.jneg_m_s3 = c.jneg_m_s3;
  m.has_wear = c.wear_J.has_value();
  m.wear_J = c.wear_J.value_or(0.0);
  // e_nrms, e_max and e_rms come from the same reference column: all or none.
  m.has_tracking = c.e_nrms_pct.has_value() && c.e_max_mm.has_value() && c.e_rms_mm.has_value();
  m.e_nrms_pct = c.e_nrms_pct.value_or(0.0);
  m.e_max_mm = c.e_max_mm.value_or(0.0);
  m.e_rms_mm = c.e_rms_mm.value_or(0.0);
  m.has_engine_speed_drop = c.engine_speed_drop_rpm.has_value();
  m.engine_speed_drop_rpm = c.engine_speed_drop_rpm.value_or(0.0);
  m.has_input_speed_drop = c.input_speed_drop_rpm.has_value();
  m.input_speed_drop_rpm = c.input_speed_drop_rpm.value_or(0.0);
  return m;
}

calib::ShiftCriteria from_lcm(const amtcal_lcm::shift_quality& m) {
  calib::ShiftCriteria c;
  c.shift_ok = m.shift_ok;
  c.failure = m.failure;
  c.k_sign = m.k_sign;
  c.t_begin_s = m.t_begin_s;
  c.t2_begin_s = m.t2_begin_s;
  c.t3_begin_s = m.t3_begin_s;
  c.t_end_s = m.t_end_s;
  c.t1_ms = m.t1_ms;
  c.t2_ms = m.t2_ms;
  c.t3_ms = m.t3_ms;
  c.tsyn_ms = m.tsyn_ms;
  c.D_m_s3 = m.D_m_s3;
  c.apos_m_s2 = m.apos_m_s2;
  c.jpos_m_s3 = m.jpos_m_s3;
  c.jneg_m_s3 = m.jneg_m_s3;
  if (m.has_wear) c.wear_J = m.wear_J;
  if (m.has_tracking) {
    c.e_nrms_pct = m.e_nrms_pct;
    c.e_max_mm = m.e_max_mm;
    c.e_rms_mm = m.e_rms_mm;
  }
  if (m.has_engine_speed_drop) c.engine_speed_drop_rpm = m.engine_speed_drop_rpm;
  if (m.has_input_speed_drop) c.input_speed_drop_rpm = m.input_speed_drop_rpm;
  return c;
}

}  // namespace amtcal::bus
