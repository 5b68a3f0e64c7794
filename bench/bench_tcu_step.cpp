// Cost of one complete 1 ms TCU step on the host, with inputs that change every step so
// the work cannot be hoisted. Instruction counts: valgrind --tool=callgrind on this binary.
#include <benchmark/benchmark.h>

#include "amtcal/tcu/tcu.hpp"

static void BM_TcuStep(benchmark::State& st) {
  amtcal::tcu::TcuState state{};
  amtcal::tcu::tcu_init(state);
  const amtcal::tcu::TcuCalibration cal = amtcal::tcu::default_calibration();
  amtcal::tcu::TcuInputs in{};
  in.sensors.battery_voltage_V = 13.5F;
  float pos_mm = 20.0F;
  for (auto _ : st) {
    pos_mm = (pos_mm > 30.0F) ? 10.0F : (pos_mm + 0.01F);
    in.sensors.gear_position_mm = pos_mm;
    benchmark::DoNotOptimize(in);
    amtcal::tcu::TcuOutputs out = amtcal::tcu::tcu_step(state, cal, in);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_TcuStep);
