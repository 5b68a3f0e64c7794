// Cost of the shift-management units in one 1 ms step (CAN rx with E2E for the frames due
// that millisecond, 21 monitors, DEM, fault reaction, strategy, CAN tx) on a simulated bus.
// Instruction counts: valgrind --tool=callgrind --toggle-collect='*shift_management_step*'
// on this binary (see the report of issue 5); the driver's own work is outside the toggle.
#include <benchmark/benchmark.h>

#include "../tests/tcu/shift_management_driver.hpp"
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
