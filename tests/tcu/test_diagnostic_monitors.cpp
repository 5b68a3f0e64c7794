// Every monitor triggers its DTC under its fault and heals when the fault goes, run through
// the event manager with the default debounce table, so the times are the documented ones.
#include <gtest/gtest.h>

#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/dem.hpp"
#include "amtcal/tcu/diagnostic_monitors.hpp"

using namespace amtcal::tcu;

namespace {

DiagnosticMonitorInputs healthy() {
  DiagnosticMonitorInputs in{};
  in.sensors = SensorInputs{20.0F, 15.0F, 0.0F, 1955.0F, 1955.0F, 1000.0F, 40.0F, 0.0F, 0.0F, 0.0F, 13.5F, 0.0F};
  in.engaged_gear = Gear::Second;  // n1 = 1000 * 1.955
  return in;
}

struct Rig {
  DiagnosticMonitorParams params = default_diagnostic_monitor_params();
  DiagnosticMonitorState state{};
  DemParams dem_params = default_dem_params();
  DemState dem{};
  DiagnosticMonitorOutput out{};
  Rig() {
    diagnostic_monitors_init(state);
    dem_init(dem);
  }
  void step(const DiagnosticMonitorInputs& in) {
    out = diagnostic_monitors_step(state, params, in);
    const DemFreezeFrame ff{0U, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, Gear::Neutral, Gear::Neutral, false};
    for (uint32_t i = 0; i < kDemEventCount; ++i) {
      dem_report(dem, dem_params, static_cast<DemEvent>(i), out.report[i], ff);
    }
  }
  bool failed(DemEvent e) const { return dem_status_bit(dem, e, kDtcTestFailed); }
  /// Steps until the event's testFailed equals want; returns the steps taken (or -1).
  int steps_until(DemEvent e, bool want, const DiagnosticMonitorInputs& in, int limit = 2000) {
    for (int k = 1; k <= limit; ++k) {
      step(in);
      if (failed(e) == want) {
        return k;
      }
    }
    return -1;
  }
};

}  // namespace

TEST(DiagnosticMonitors, HealthyInputsSetNoFault) {
  Rig rig;
  rig.steps_until(DemEvent::GearPositionRange, true, healthy(), 500);
  for (uint32_t i = 0; i < kDemEventCount; ++i) {
    EXPECT_FALSE(rig.failed(static_cast<DemEvent>(i))) << i;
  }
  EXPECT_TRUE(rig.out.pressure_permits_shift);
}

TEST(DiagnosticMonitors, PositionSensorRangeTriggersAfter10msAndHealsAfter50ms) {
  const DemEvent events[3] = {DemEvent::GearPositionRange, DemEvent::GatePositionRange, DemEvent::ClutchPositionRange};
  for (int k = 0; k < 3; ++k) {
    Rig rig;
    rig.step(healthy());
    DiagnosticMonitorInputs in = healthy();
    float* pos[3] = {&in.sensors.gear_position_mm, &in.sensors.gate_position_mm, &in.sensors.clutch_position_mm};
    *pos[k] = 45.0F;
    EXPECT_EQ(rig.steps_until(events[k], true, in), 10) << k;          // +10 per ms to 100
    EXPECT_EQ(rig.steps_until(events[k], false, healthy()), 50) << k;  // jump to 0, -2 per ms to -100
  }
}

TEST(DiagnosticMonitors, PositionRateTriggersOnAnImpossibleJitter) {
  Rig rig;
  rig.step(healthy());
  // A sensor toggling 5 mm every ms (5000 mm/s, beyond the 1500 mm/s the actuator reaches).
  int failed_at = -1;
  DiagnosticMonitorInputs in = healthy();
  for (int k = 1; k <= 200 && failed_at < 0; ++k) {
    in.sensors.gear_position_mm = (k % 2 == 0) ? 20.0F : 25.0F;
    rig.step(in);
    if (rig.failed(DemEvent::GearPositionRate)) {
      failed_at = k;
    }
  }
  EXPECT_EQ(failed_at, 50);  // plausibility profile: +2 per ms to 100
  EXPECT_FALSE(rig.failed(DemEvent::GearPositionRange));
  // A real shift movement (10 mm in 75 ms) is no fault.
  Rig fresh;
  in = healthy();
  for (int k = 0; k < 75; ++k) {
    in.sensors.gear_position_mm = 20.0F - 10.0F * static_cast<float>(k) / 75.0F;
    fresh.step(in);
    EXPECT_EQ(fresh.out.report[dem_index(DemEvent::GearPositionRate)], k == 0 ? DemReport::None : DemReport::Prepassed)
        << "no rate before a second sample";
  }
  EXPECT_FALSE(fresh.failed(DemEvent::GearPositionRate));
}

TEST(DiagnosticMonitors, SpeedPlausibilityInGearOnly) {
  Rig rig;
  DiagnosticMonitorInputs in = healthy();
  in.sensors.input_shaft_speed_rpm = 1700.0F;  // expected 1955 +- (50 + 3 %) = +-108.7
  EXPECT_EQ(rig.steps_until(DemEvent::SpeedPlausibility, true, in), 50);
  EXPECT_EQ(rig.steps_until(DemEvent::SpeedPlausibility, false, healthy()), 100);
  // Within the tolerance: 1955 - 100 passes.
  in.sensors.input_shaft_speed_rpm = 1855.0F;
  EXPECT_EQ(rig.steps_until(DemEvent::SpeedPlausibility, true, in, 500), -1);
  // Not tested while shifting or in neutral: the counter does not move.
  in.sensors.input_shaft_speed_rpm = 500.0F;
  in.shift_active = true;
  rig.step(in);
  EXPECT_EQ(rig.out.report[dem_index(DemEvent::SpeedPlausibility)], DemReport::None);
  in.shift_active = false;
  in.engaged_gear = Gear::Neutral;
  rig.step(in);
  EXPECT_EQ(rig.out.report[dem_index(DemEvent::SpeedPlausibility)], DemReport::None);
}

TEST(DiagnosticMonitors, AccumulatorPressureInhibitsAtOnceAndSetsTheDtcAfter200ms) {
  Rig rig;
  rig.step(healthy());
  ASSERT_TRUE(rig.out.pressure_permits_shift);
  DiagnosticMonitorInputs in = healthy();
  in.sensors.accumulator_pressure_bar = 20.0F;
  rig.step(in);
  EXPECT_FALSE(rig.out.pressure_permits_shift) << "no shift below the threshold, without debounce";
  EXPECT_EQ(rig.steps_until(DemEvent::AccumulatorPressureLow, true, in), 199);
  in.sensors.accumulator_pressure_bar = 26.0F;  // above the threshold, below the recovery level
  EXPECT_EQ(rig.steps_until(DemEvent::AccumulatorPressureLow, false, in), 200);
  EXPECT_FALSE(rig.out.pressure_permits_shift);
  in.sensors.accumulator_pressure_bar = 29.0F;
  rig.step(in);
  EXPECT_TRUE(rig.out.pressure_permits_shift);
}

TEST(DiagnosticMonitors, ValveOpenAndShortCircuit) {
  const DemEvent open[3] = {DemEvent::Pcv1OpenCircuit, DemEvent::Pcv2OpenCircuit, DemEvent::ClutchValveOpenCircuit};
  const DemEvent shorted[3] = {DemEvent::Pcv1ShortCircuit, DemEvent::Pcv2ShortCircuit,
                               DemEvent::ClutchValveShortCircuit};
  for (int k = 0; k < 3; ++k) {
    Rig rig;
    DiagnosticMonitorInputs in = healthy();
    float* current[3] = {&in.sensors.pcv1_current_A, &in.sensors.pcv2_current_A, &in.sensors.clutch_valve_current_A};
    in.valve_command_A[k] = 1.2F;
    *current[k] = 0.0F;  // commanded, nothing flows: open coil
    EXPECT_EQ(rig.steps_until(open[k], true, in), 10) << k;
    EXPECT_FALSE(rig.failed(shorted[k]));
    *current[k] = 1.15F;
    EXPECT_EQ(rig.steps_until(open[k], false, in), 50) << k;
    *current[k] = 3.0F;  // 1.8 A above the command: short
    EXPECT_EQ(rig.steps_until(shorted[k], true, in), 10) << k;
    *current[k] = 1.2F;
    EXPECT_EQ(rig.steps_until(shorted[k], false, in), 50) << k;
    in.valve_command_A[k] = 0.0F;
    *current[k] = 7.0F;  // at the chopper limit with nothing commanded
    EXPECT_EQ(rig.steps_until(shorted[k], true, in), 10) << k;
  }
}

TEST(DiagnosticMonitors, ShiftNotFinishedInTime) {
  Rig rig;
  DiagnosticMonitorInputs in = healthy();
  in.shift_active = true;
  in.shift_elapsed_ms = 1500;
  rig.step(in);
  EXPECT_FALSE(rig.failed(DemEvent::ShiftTimeout));
  in.shift_elapsed_ms = 1501;
  rig.step(in);
  EXPECT_TRUE(rig.failed(DemEvent::ShiftTimeout));
  in.shift_active = false;
  in.shift_finished = true;
  rig.step(in);
  EXPECT_FALSE(rig.failed(DemEvent::ShiftTimeout));
  // A state timeout of the gear-shift state machine fails the event at once.
  in.shift_finished = false;
  in.shift_active = true;
  in.shift_elapsed_ms = 300;
  in.shift_timed_out = true;
  rig.step(in);
  EXPECT_TRUE(rig.failed(DemEvent::ShiftTimeout));
}

TEST(DiagnosticMonitors, CanTimeoutsAndE2eErrorsFromTheReceiver) {
  Rig rig;
  CanRxState rx{};
  can_rx_init(rx);
  E2eP01SenderState ems{};
  e2e_p01_sender_init(ems);
  DiagnosticMonitorInputs in = healthy();
  // Nothing on the bus: the engine ECU times out after 50 ms, the others after 100 ms.
  int ems_at = -1;
  int esc_at = -1;
  for (int ms = 1; ms <= 150; ++ms) {
    can_rx_step(rx, nullptr, 0U);
    diagnostic_monitor_can_inputs(rx, in);
    rig.step(in);
    if (ems_at < 0 && rig.failed(DemEvent::CanTimeoutEms)) ems_at = ms;
    if (esc_at < 0 && rig.failed(DemEvent::CanTimeoutEsc)) esc_at = ms;
  }
  EXPECT_EQ(ems_at, 50);
  EXPECT_EQ(esc_at, 100);
  EXPECT_TRUE(rig.failed(DemEvent::CanTimeoutScu));
  // Corrupted engine frames: 4 rejected frames qualify the E2E event.
  for (int k = 1; k <= 4; ++k) {
    CanFrame f = can_frame_for(CanMessage::EmsEngine);
    e2e_p01_protect(can_message(CanMessage::EmsEngine).e2e, ems, f.data);
    f.data[0] = static_cast<uint8_t>(f.data[0] ^ 0xFFU);
    can_rx_step(rx, &f, 1U);
    diagnostic_monitor_can_inputs(rx, in);
    rig.step(in);
    EXPECT_EQ(rig.failed(DemEvent::CanE2eError), k == 4) << k;
  }
  // Good frames: the timeout heals at once (the message is valid), the E2E event after
  // 40 (from +100 at -5 per good frame to -100).
  int e2e_healed = -1;
  for (int k = 1; k <= 50; ++k) {
    CanFrame f = can_frame_for(CanMessage::EmsEngine);
    CanFrame p = can_frame_for(CanMessage::EmsPedal);
    e2e_p01_protect(can_message(CanMessage::EmsEngine).e2e, ems, f.data);
    static E2eP01SenderState pedal{};
    e2e_p01_protect(can_message(CanMessage::EmsPedal).e2e, pedal, p.data);
    const CanFrame frames[2] = {f, p};
    can_rx_step(rx, frames, 2U);
    diagnostic_monitor_can_inputs(rx, in);
    rig.step(in);
    EXPECT_FALSE(rig.failed(DemEvent::CanTimeoutEms)) << k;
    if (e2e_healed < 0 && !rig.failed(DemEvent::CanE2eError)) e2e_healed = k;
  }
  EXPECT_EQ(e2e_healed, 40);
}

TEST(DiagnosticMonitors, StepOverrunDebounce) {
  // Counter arithmetic of the overrun profile (+20 per overrun, -1 per good step, fail at 100,
  // heal at -100): scheduling jitter heals, sustained overload fails.
  Rig rig;
  DiagnosticMonitorInputs in = healthy();
  // An isolated overrun every 25 steps never qualifies (net -4 per period).
  for (int k = 1; k <= 2000; ++k) {
    in.step_overrun = (k % 25 == 0);
    rig.step(in);
    EXPECT_FALSE(rig.failed(DemEvent::StepOverrun)) << k;
  }
  // Nor does a burst of 4 back to back, once every 100 steps (+80, then -96).
  Rig bursts;
  for (int k = 1; k <= 2000; ++k) {
    in.step_overrun = (k % 100) < 4;
    bursts.step(in);
    EXPECT_FALSE(bursts.failed(DemEvent::StepOverrun)) << k;
  }
  // A sustained rate above 1 in 20 steps qualifies: one overrun every 10 steps gains +11 per
  // period, from a fresh counter at 0.
  Rig sustained;
  int failed_at = -1;
  for (int k = 1; k <= 200 && failed_at < 0; ++k) {
    in.step_overrun = (k % 10 == 0);
    sustained.step(in);
    if (sustained.failed(DemEvent::StepOverrun)) failed_at = k;
  }
  EXPECT_EQ(failed_at, 100);  // counter after overrun n (at step 10n): 20n - 9n = 11n >= 100 at n = 10
  // Overruns in a row qualify after 5 from a fresh counter; healing takes 200 good steps.
  Rig fresh;
  in.step_overrun = true;
  EXPECT_EQ(fresh.steps_until(DemEvent::StepOverrun, true, in), 5);
  in.step_overrun = false;
  EXPECT_EQ(fresh.steps_until(DemEvent::StepOverrun, false, in), 200);
}

TEST(DiagnosticMonitors, NonFiniteSensorValue) {
  Rig rig;
  DiagnosticMonitorInputs in = healthy();
  in.sensor_value_replaced = true;
  EXPECT_EQ(rig.steps_until(DemEvent::SensorSignalInvalid, true, in), 10);
  in.sensor_value_replaced = false;
  EXPECT_EQ(rig.steps_until(DemEvent::SensorSignalInvalid, false, in), 50);
}
