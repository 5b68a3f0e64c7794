// Minimal bare-metal program for the footprint measurement: one TCU instance in static
// storage, stepped in a loop where the board's 1 ms timer interrupt would call it. The I/O
// drivers of a real TCU would fill g_tcu_inputs and read g_tcu_outputs; external linkage
// keeps the compiler from optimizing the step away. Built only by the cortex-m7 preset.
#include "amtcal/tcu/tcu.hpp"

// The calibration is constant data in flash (constexpr default_calibration()).
constexpr amtcal::tcu::TcuCalibration kCalibration = amtcal::tcu::default_calibration();
amtcal::tcu::TcuState g_tcu_state;
amtcal::tcu::TcuInputs g_tcu_inputs;
amtcal::tcu::TcuOutputs g_tcu_outputs;

int main() {
  amtcal::tcu::tcu_init(g_tcu_state);
  for (;;) {
    g_tcu_outputs = amtcal::tcu::tcu_step(g_tcu_state, kCalibration, g_tcu_inputs);
  }
}
