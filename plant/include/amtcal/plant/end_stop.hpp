// End stops of a translating mass (PCV plunger, shift sleeve, clutch piston) as modes, the way
// Modelica's MassWithStopAndFriction treats them: while free the mass moves and the stop
// positions are root functions; on reaching a stop the mass is held there (inelastic impact,
// velocity set to zero) and the root function becomes the net force, which releases the mass
// as soon as it points away from the stop.
#ifndef AMTCAL_PLANT_END_STOP_HPP
#define AMTCAL_PLANT_END_STOP_HPP

#include <cstdint>

namespace amtcal::plant {

enum class StopMode : std::uint8_t { Free = 0, AtLower = 1, AtUpper = 2 };

struct EndStops {
  double lower_m = 0.0;
  double upper_m = 0.0;
  /// The free-motion roots are offset by this much beyond each stop, so that a mass released
  /// exactly at a stop starts with a positive root function (a root that starts at zero would
  /// let CVODE miss the next contact).
  double root_offset_m = 1e-9;
};

/// Root functions of a mass between two stops: two values, both positive while the mode holds.
/// Free: distance to each stop. At a stop: the net force pushing the mass away from it (the
/// second value is held at +1).
void end_stop_roots(const EndStops& stops, StopMode mode, double position_m, double net_force_N, double* g2);

/// Outcome of a stop event.
struct EndStopTransition {
  StopMode mode = StopMode::Free;
  bool impact = false;  ///< inelastic impact: set the position to impact_position_m and the velocity to 0
  double impact_position_m = 0.0;
};

/// Mode after root `index` (0 or 1) of end_stop_roots() fell through zero. Reaching a stop is an
/// inelastic impact; the mass stays held if the net force pushes into the stop.
EndStopTransition end_stop_transition(const EndStops& stops, StopMode mode, int index, double net_force_N);

/// Acceleration to integrate: the free acceleration, or zero while held at a stop.
inline double end_stop_acceleration(StopMode mode, double free_acceleration_m_s2) {
  return mode == StopMode::Free ? free_acceleration_m_s2 : 0.0;
}

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_END_STOP_HPP
