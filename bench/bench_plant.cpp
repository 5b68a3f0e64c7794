// Plant benchmark: the full plant advanced through a representative 1->2 power upshift window
// with new inputs every 1 ms (as in SiL): torque intervention, clutch opening, sleeve out of 1st
// through neutral into 2nd on PCV1 (with 120 Hz current dither, so the inputs really change
// every millisecond), clutch closing, torque back. Reports µs per simulated ms (counter
// "us_per_sim_ms") and the real-time factor ("realtime_factor" = simulated / wall time).
#include <benchmark/benchmark.h>

#include <cmath>

#include "amtcal/plant/constants.hpp"
#include "amtcal/plant/plant.hpp"

namespace {

using namespace amtcal::plant;

constexpr int kWindowSteps = 600;  // 600 ms: the thesis's shift (Fig. 2.33) without the closing tail
constexpr double kBattery_V = 13.5;

PlantInputs shift_window_inputs(const PlantParams& p, int k) {
  const double t = k * kStep_s;
  PlantInputs in;
  in.accelerator_pedal_pct = 40.0;
  // Torque intervention down over 50 ms, back up after the clutch closes.
  in.torque_intervention_active = t < 0.55;
  in.engine_torque_request_Nm = t < 0.05 ? 80.0 * (1.0 - t / 0.05) : (t < 0.45 ? 0.0 : 80.0 * (t - 0.45) / 0.1);
  // Clutch valve: open (towards supply) from 20 ms, release (clutch closes) from 380 ms.
  in.clutch_valve_voltage_V =
      (t > 0.02 && t < 0.38) ? 10.0 : 4.3;  // then slightly below the null current: the clutch closes over ~0.1 s
  // PCV1 pushes the sleeve out of 1st, through neutral, into 2nd from 120 ms to 360 ms; 120 Hz dither.
  const double dither_V = 0.05 * kBattery_V * std::sin(2.0 * kPi * 120.0 * t);
  in.pcv1_voltage_V = (t > 0.12 && t < 0.36) ? 1.2 * p.pcv1.coil_resistance_Ohm + dither_V : 0.0;
  in.pcv2_voltage_V = 0.0;
  return in;
}

void BM_PlantShiftWindow(benchmark::State& state) {
  PlantParams p = lupo_amt_parameters();
  p.solver.method = static_cast<IntegrationMethod>(state.range(0));
  Plant plant(p, OperatingPoint::first_gear_driving(1650.0));
  // Settle in 1st before the window and keep that state (what an optimizer would do).
  PlantInputs cruise;
  cruise.accelerator_pedal_pct = 40.0;
  for (int k = 0; k < 50; ++k) plant.advance(cruise, kStep_s);
  const PlantSnapshot pre_shift = plant.snapshot();
  long steps = 0;
  long failures = 0;
  int final_gear = 0;
  for (auto _ : state) {
    plant.restore(pre_shift);
    for (int k = 0; k < kWindowSteps; ++k) {
      const AdvanceResult r = plant.advance(shift_window_inputs(p, k), kStep_s);
      if (!r.ok()) {
        ++failures;
        break;
      }
      final_gear = r.outputs().engaged_gear;
      ++steps;
    }
  }
  const SolverStats s = plant.solver_stats();
  state.counters["us_per_sim_ms"] =
      benchmark::Counter(static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(steps) * kStep_s, benchmark::Counter::kIsRate);
  state.counters["final_gear"] = final_gear;
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["cvode_steps_total"] = static_cast<double>(s.steps);
  state.counters["rhs_total"] = static_cast<double>(s.rhs_evaluations);
}
// Argument: the integrator (0 = CVODE BDF, 1 = ARKODE ESDIRK, the default).
BENCHMARK(BM_PlantShiftWindow)
    ->ArgName("method")
    ->Arg(static_cast<long>(IntegrationMethod::ArkodeDirk))
    ->Arg(static_cast<long>(IntegrationMethod::CvodeBdf))
    ->Unit(benchmark::kMillisecond);

}  // namespace
