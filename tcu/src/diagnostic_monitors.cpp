#include "amtcal/tcu/diagnostic_monitors.hpp"

#include "amtcal/tcu/gear_ratios.hpp"
#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

DemReport judge(bool fault) { return fault ? DemReport::Prefailed : DemReport::Prepassed; }
DemReport qualified(bool fault) { return fault ? DemReport::Failed : DemReport::Passed; }

void set(DiagnosticMonitorOutput& out, DemEvent e, DemReport r) { out.report[dem_index(e)] = r; }

constexpr DemEvent kRangeEvent[kPositionSensorCount] = {DemEvent::GearPositionRange, DemEvent::GatePositionRange,
                                                        DemEvent::ClutchPositionRange};
constexpr DemEvent kRateEvent[kPositionSensorCount] = {DemEvent::GearPositionRate, DemEvent::GatePositionRate,
                                                       DemEvent::ClutchPositionRate};
constexpr DemEvent kOpenEvent[kValveCount] = {DemEvent::Pcv1OpenCircuit, DemEvent::Pcv2OpenCircuit,
                                              DemEvent::ClutchValveOpenCircuit};
constexpr DemEvent kShortEvent[kValveCount] = {DemEvent::Pcv1ShortCircuit, DemEvent::Pcv2ShortCircuit,
                                               DemEvent::ClutchValveShortCircuit};

void monitor_positions(DiagnosticMonitorState& state, const DiagnosticMonitorParams& p,
                       const DiagnosticMonitorInputs& in, DiagnosticMonitorOutput& out) {
  const float position[kPositionSensorCount] = {in.sensors.gear_position_mm, in.sensors.gate_position_mm,
                                                in.sensors.clutch_position_mm};
  for (uint32_t k = 0U; k < kPositionSensorCount; ++k) {
    const bool out_of_range = (position[k] < p.position_min_mm[k]) || (position[k] > p.position_max_mm[k]);
    set(out, kRangeEvent[k], judge(out_of_range));
    if (state.have_last_position) {
      const float rate_mm_s = abs_f(position[k] - state.last_position_mm[k]) / kStepTime_s;
      set(out, kRateEvent[k], judge(rate_mm_s > p.position_max_rate_mm_s[k]));
    }
    state.last_position_mm[k] = position[k];
  }
  state.have_last_position = true;
}

void monitor_speeds(const DiagnosticMonitorParams& p, const DiagnosticMonitorInputs& in, DiagnosticMonitorOutput& out) {
  const float ratio = gear_ratio(in.engaged_gear);
  const float n1_expected_rpm = abs_f(in.sensors.output_shaft_speed_rpm) * ratio;
  if ((ratio <= 0.0F) || in.shift_active || (n1_expected_rpm < p.speed_test_min_rpm)) {
    return;  // not testable: neutral, shifting, or too slow for the speed sensors
  }
  const float deviation_rpm = abs_f(abs_f(in.sensors.input_shaft_speed_rpm) - n1_expected_rpm);
  const float allowed_rpm = p.speed_tolerance_rpm + (p.speed_tolerance_fraction * n1_expected_rpm);
  set(out, DemEvent::SpeedPlausibility, judge(deviation_rpm > allowed_rpm));
}

void monitor_pressure(DiagnosticMonitorState& state, const DiagnosticMonitorParams& p,
                      const DiagnosticMonitorInputs& in, DiagnosticMonitorOutput& out) {
  const float pressure_bar = in.sensors.accumulator_pressure_bar;
  if (pressure_bar < p.accumulator_min_bar) {
    state.pressure_low = true;
  } else if (pressure_bar >= p.accumulator_recover_bar) {
    state.pressure_low = false;
  } else {
    // hysteresis band: keep
  }
  set(out, DemEvent::AccumulatorPressureLow, judge(pressure_bar < p.accumulator_min_bar));
  out.pressure_permits_shift = !state.pressure_low;
}

void monitor_valves(const DiagnosticMonitorParams& p, const DiagnosticMonitorInputs& in, DiagnosticMonitorOutput& out) {
  const float measured[kValveCount] = {in.sensors.pcv1_current_A, in.sensors.pcv2_current_A,
                                       in.sensors.clutch_valve_current_A};
  for (uint32_t k = 0U; k < kValveCount; ++k) {
    const float command_A = abs_f(finite_or(in.valve_command_A[k], 0.0F));
    const float current_A = abs_f(measured[k]);
    if (command_A >= p.valve_open_min_command_A) {
      set(out, kOpenEvent[k], judge(current_A < p.valve_open_max_current_A));
    }
    const bool shorted = (current_A > p.valve_short_current_A) || (current_A > (command_A + p.valve_short_excess_A));
    set(out, kShortEvent[k], judge(shorted));
  }
}

}  // namespace

void diagnostic_monitor_can_inputs(const CanRxState& rx, DiagnosticMonitorInputs& inputs) {
  const CanRxMessageStatus& engine = rx.message[static_cast<uint32_t>(CanMessage::EmsEngine)];
  const CanRxMessageStatus& pedal = rx.message[static_cast<uint32_t>(CanMessage::EmsPedal)];
  inputs.ems_timeout = engine.timed_out || pedal.timed_out;
  inputs.esc_timeout = rx.message[static_cast<uint32_t>(CanMessage::EscWheels)].timed_out;
  inputs.scu_timeout = rx.message[static_cast<uint32_t>(CanMessage::ScuDriver)].timed_out;
  inputs.can_frame_rejected = false;
  inputs.can_frame_accepted = false;
  for (uint32_t m = 0U; m < kCanRxMessageCount; ++m) {
    inputs.can_frame_rejected = inputs.can_frame_rejected || rx.message[m].rejected_this_step;
    inputs.can_frame_accepted = inputs.can_frame_accepted || rx.message[m].accepted_this_step;
  }
}

void diagnostic_monitors_init(DiagnosticMonitorState& state) {
  for (uint32_t k = 0U; k < kPositionSensorCount; ++k) {
    state.last_position_mm[k] = 0.0F;
  }
  state.have_last_position = false;
  state.pressure_low = true;  // no shift before the first good pressure reading
}

DiagnosticMonitorOutput diagnostic_monitors_step(DiagnosticMonitorState& state, const DiagnosticMonitorParams& params,
                                                 const DiagnosticMonitorInputs& inputs) {
  DiagnosticMonitorOutput out{};
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    out.report[i] = DemReport::None;
  }
  out.pressure_permits_shift = false;
  monitor_positions(state, params, inputs, out);
  monitor_speeds(params, inputs, out);
  monitor_pressure(state, params, inputs, out);
  monitor_valves(params, inputs, out);
  if (inputs.shift_timed_out || (inputs.shift_active && (inputs.shift_elapsed_ms > params.shift_timeout_ms))) {
    set(out, DemEvent::ShiftTimeout, DemReport::Failed);
  } else if (inputs.shift_finished) {
    set(out, DemEvent::ShiftTimeout, DemReport::Passed);
  } else {
    // no result this step
  }
  set(out, DemEvent::CanTimeoutEms, qualified(inputs.ems_timeout));
  set(out, DemEvent::CanTimeoutEsc, qualified(inputs.esc_timeout));
  set(out, DemEvent::CanTimeoutScu, qualified(inputs.scu_timeout));
  if (inputs.can_frame_rejected) {
    set(out, DemEvent::CanE2eError, DemReport::Prefailed);
  } else if (inputs.can_frame_accepted) {
    set(out, DemEvent::CanE2eError, DemReport::Prepassed);
  } else {
    // no frame, no result
  }
  set(out, DemEvent::StepOverrun, judge(inputs.step_overrun));
  set(out, DemEvent::SensorSignalInvalid, judge(inputs.sensor_value_replaced));
  return out;
}

}  // namespace tcu
}  // namespace amtcal
