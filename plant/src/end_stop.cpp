#include "amtcal/plant/end_stop.hpp"

namespace amtcal::plant {

namespace {
constexpr double kEndStopReleaseMargin_N = 1e-6;
}  // namespace

void end_stop_roots(const EndStops& stops, StopMode mode, double position_m, double net_force_N, double* g2) {
  switch (mode) {
    case StopMode::Free:
      g2[0] = position_m - stops.lower_m + stops.root_offset_m;
      g2[1] = stops.upper_m + stops.root_offset_m - position_m;
      break;
    case StopMode::AtLower:
      // Held while the force pushes into the stop (negative); the root fires when it turns
      // positive (by a margin, so that a force of exactly zero at the impact is not a zero root).
      g2[0] = -net_force_N + kEndStopReleaseMargin_N;
      g2[1] = 1.0;
      break;
    case StopMode::AtUpper:
      g2[0] = net_force_N + kEndStopReleaseMargin_N;  // held while the force pushes up into the stop
      g2[1] = 1.0;
      break;
  }
}

EndStopTransition end_stop_transition(const EndStops& stops, StopMode mode, int index, double net_force_N) {
  EndStopTransition t;
  t.mode = mode;
  switch (mode) {
    case StopMode::Free:
      t.impact = true;
      if (index == 0) {
        t.impact_position_m = stops.lower_m;
        t.mode = net_force_N <= 0.0 ? StopMode::AtLower : StopMode::Free;
      } else {
        t.impact_position_m = stops.upper_m;
        t.mode = net_force_N >= 0.0 ? StopMode::AtUpper : StopMode::Free;
      }
      break;
    case StopMode::AtLower:
    case StopMode::AtUpper:
      if (index == 0) t.mode = StopMode::Free;  // the net force turned away from the stop
      break;
  }
  return t;
}

}  // namespace amtcal::plant
