#include "amtcal/plant/gate_selection.hpp"

#include <cmath>

namespace amtcal::plant {

Gate gate_from_switch_valves(bool sv1_on, bool sv2_on) {
  if (sv1_on && sv2_on) return Gate::G34;
  if (!sv1_on && sv2_on) return Gate::G5;
  if (sv1_on && !sv2_on) return Gate::GR;
  return Gate::G12;
}

double gate_target_position_m(const GateSelectionParams& p, double sv1, double sv2) {
  const auto pos = [&p](Gate g) { return p.gate_position_m[static_cast<std::size_t>(g)]; };
  return (1.0 - sv1) * (1.0 - sv2) * pos(Gate::G12) + sv1 * sv2 * pos(Gate::G34) + (1.0 - sv1) * sv2 * pos(Gate::G5) +
         sv1 * (1.0 - sv2) * pos(Gate::GR);
}

GateSelectionState gate_selection_derivative(const GateSelectionParams& p, const GateSelectionState& x, bool sv1_on,
                                             bool sv2_on, bool finger_in_neutral) {
  GateSelectionState d;
  d.sv1 = ((sv1_on ? 1.0 : 0.0) - x.sv1) / p.switch_valve_time_constant_s;
  d.sv2 = ((sv2_on ? 1.0 : 0.0) - x.sv2) / p.switch_valve_time_constant_s;
  d.position_m =
      finger_in_neutral ? (gate_target_position_m(p, x.sv1, x.sv2) - x.position_m) / p.cylinder_time_constant_s : 0.0;
  return d;
}

Gate nearest_gate(const GateSelectionParams& p, double position_m) {
  Gate best = Gate::G12;
  double best_distance = 1e9;
  for (std::size_t i = 0; i < p.gate_position_m.size(); ++i) {
    const double distance = std::abs(position_m - p.gate_position_m[i]);
    if (distance < best_distance) {
      best_distance = distance;
      best = static_cast<Gate>(i);
    }
  }
  return best;
}

double gate_cylinder_flow_m3_s(const GateSelectionParams& p, double velocity_m_s) {
  return p.cylinder_area_m2 * std::abs(velocity_m_s);
}

}  // namespace amtcal::plant
