// Cost of one complete 1 ms TCU step on the host during a realistic 1 -> 2 power upshift:
// the kinematic vehicle double (tests/support/tcu_vehicle_double.hpp) drives the car up to
// the shift outside the timing, the inputs of the 1500 steps from the shift request on
// (CAN frames included) are recorded, and the timed loop replays them from the recorded TCU
// state (restored at every wrap, so each pass runs the same shift). Instruction counts:
// see shift_step_under_test.
#include <benchmark/benchmark.h>

#include <vector>

#include "amtcal/tcu/tcu.hpp"
#include "tcu_vehicle_double.hpp"

namespace {
// The timed step alone, so callgrind can count it without the set-up drive:
// valgrind --tool=callgrind --toggle-collect='*shift_step_under_test*' amtcal-bench --benchmark_filter=BM_TcuStep
__attribute__((noinline)) amtcal::tcu::TcuOutputs shift_step_under_test(amtcal::tcu::TcuState& state,
                                                                        const amtcal::tcu::TcuCalibration& cal,
                                                                        const amtcal::tcu::TcuInputs& in) {
  return amtcal::tcu::tcu_step(state, cal, in);
}
}  // namespace

static void BM_TcuStep(benchmark::State& st) {
  const amtcal::tcu::TcuCalibration cal = amtcal::tcu::default_calibration();
  amtcal::tcu::TcuState state{};
  amtcal::tcu::tcu_init(state);
  amtcal::tcu::testing_support::TcuVehicleDouble car;
  car.pedal_pct = 30.0F;
  // Up to the 1 -> 2 shift request (bounded: 20 s of driving).
  for (int k = 0; k < 20000; ++k) {
    const bool first = state.gear_shift.engaged_gear == amtcal::tcu::Gear::First;
    const amtcal::tcu::TcuInputs in = car.inputs();
    if (first && state.shift_management_out.strategy.target_gear == amtcal::tcu::Gear::Second) break;
    car.advance(amtcal::tcu::tcu_step(state, cal, in));
  }
  const amtcal::tcu::TcuState at_shift = state;
  std::vector<amtcal::tcu::TcuInputs> inputs;
  inputs.reserve(1500U);
  for (int k = 0; k < 1500; ++k) {
    inputs.push_back(car.inputs());
    car.advance(amtcal::tcu::tcu_step(state, cal, inputs.back()));
  }
  if (state.gear_shift.engaged_gear != amtcal::tcu::Gear::Second) {
    st.SkipWithError("the recorded steps do not contain a complete 1 -> 2 shift");
    return;
  }
  state = at_shift;
  std::size_t i = 0U;
  for (auto _ : st) {
    if (i == inputs.size()) {
      i = 0U;
      state = at_shift;
    }
    amtcal::tcu::TcuOutputs out = shift_step_under_test(state, cal, inputs[i++]);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_TcuStep);
