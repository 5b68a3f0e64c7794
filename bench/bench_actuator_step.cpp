// Cost of one complete actuator-control step (trajectory, ASMC with fuzzy tuner, SMPC and
// SMSC all active, clutch slip control, three current loops with dither), with inputs that
// change every step. Instruction counts: valgrind --tool=callgrind on this binary
// (--benchmark_filter=BM_ActuatorControlStep); see docs/TCU_CONTROL.md.
#include <benchmark/benchmark.h>

#include "amtcal/tcu/actuator_control.hpp"

static void BM_ActuatorControlStep(benchmark::State& st) {
  using namespace amtcal::tcu;
  ActuatorControlState state{};
  actuator_control_init(state);
  const ActuatorCalibration cal = default_actuator_calibration();
  // 1 s trajectory so most steps run with the SMSC (t2 = 500 ms) as well; restarted by one
  // Off step every 1000 steps.
  ActuatorCalibration slow = cal;
  slow.trajectory.t1_ms = 200.0F;
  slow.trajectory.t2_ms = 600.0F;
  slow.trajectory.t3_ms = 190.0F;
  ActuatorCommand cmd{
      SyncMode::Shift, Gear::Second, 20.0F, ClutchMode::Slip, 4.0F, 300.0F, durations_of(slow.trajectory)};
  ActuatorMeasurements m{};
  m.battery_voltage_V = 13.5F;
  m.pcv1_current_A = 0.7F;
  m.pcv2_current_A = 0.6F;
  m.clutch_valve_current_A = 1.0F;
  uint32_t k = 0U;
  for (auto _ : st) {
    ++k;
    cmd.sync_mode = ((k % 1000U) == 0U) ? SyncMode::Off : SyncMode::Shift;
    const float f = static_cast<float>(k % 1000U);
    m.gear_position_mm = 20.0F + 0.01F * f;
    m.speed_diff_rad_s = -30.0F + 0.03F * f;
    m.clutch_position_mm = 4.0F + 0.001F * f;
    m.clutch_slip_rpm = 250.0F + 0.1F * f;
    benchmark::DoNotOptimize(m);
    ActuatorControlOutput out = actuator_control_step(state, slow, cmd, m);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ActuatorControlStep);
