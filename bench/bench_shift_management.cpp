// Cost of the shift-management units in one 1 ms step (CAN rx with E2E for the frames due
// that millisecond, 21 monitors, DEM, fault reaction, strategy, CAN tx) on a simulated bus.
// Instruction counts: valgrind --tool=callgrind --toggle-collect='*shift_management_step*'
// on this binary; the driver's own work is outside the toggle.
#include <benchmark/benchmark.h>

#include "../tests/tcu/shift_management_driver.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/shift_management.hpp"

static void BM_ShiftManagementStep(benchmark::State& st) {
  using namespace amtcal::tcu;
  const ShiftManagementParams params = default_shift_management_params();
  ShiftManagementState state{};
  shift_management_init(state);
  testing_support::SimulatedVehicle car;
  car.accel_kmh_per_s = 0.0F;
  ShiftManagementInputs in{};
  ShiftManagementOutputs out{};
  uint32_t ms = 0U;
  for (auto _ : st) {
    car.inputs(ms++, in);
    benchmark::DoNotOptimize(in);
    shift_management_step(state, params, in, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ShiftManagementStep);

// The gear-shift state machine alone, shifting 1 -> 5 -> 1 against the actuator test double.
static void BM_GearShiftStep(benchmark::State& st) {
  using namespace amtcal::tcu;
  const GearShiftParams params = default_gear_shift_params();
  GearShiftState machine{};
  gear_shift_init(machine, Gear::First);
  testing_support::ActuatorDouble actuators;
  GearShiftOutput out{};
  const Gear cycle[8] = {Gear::Second, Gear::Third, Gear::Fourth, Gear::Fifth,
                         Gear::Fourth, Gear::Third, Gear::Second, Gear::First};
  uint32_t next = 0U;
  for (auto _ : st) {
    if (out.state == ShiftState::Idle) {
      next = (next + 1U) % 8U;
    }
    const GearShiftInputs in{cycle[next], true, actuators.feedback(), 358.0F};  // middle pick t1 + t2 + t3
    benchmark::DoNotOptimize(in);
    out = gear_shift_step(machine, params, in);
    benchmark::DoNotOptimize(out);
    actuators.update(out.command);
  }
}
BENCHMARK(BM_GearShiftStep);
