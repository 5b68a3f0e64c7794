// Switch valves SV1/SV2 and the gate-selection cylinder (thesis §2.1.1, Fig. 2.2, Table 2.1).
// Each switch valve responds with a first-order lag (SPEC §3.9: about 8 ms); the two valve
// states select the gate, and the gate-selection piston rocker follows the selected gate
// position with its own first-order lag. Table 2.1: SV1/SV2 off/off -> gate 1/2, on/on -> 3/4,
// off/on -> 5, on/off -> R. The thesis notes that gate selection hardly influences shift
// quality (§2.1.1), so the cylinder is modelled kinematically, not with chamber pressures.
#ifndef AMTCAL_PLANT_GATE_SELECTION_HPP
#define AMTCAL_PLANT_GATE_SELECTION_HPP

#include <array>
#include <cstdint>

namespace amtcal::plant {

enum class Gate : std::uint8_t { G12 = 0, G34 = 1, G5 = 2, GR = 3 };

struct GateSelectionParams {
  double switch_valve_time_constant_s = 8.0e-3;  ///< SPEC §3.9 (5-20 ms)
  double cylinder_time_constant_s = 15.0e-3;     ///< assumed: rocker settles in ~50 ms, as a small double-acting piston
  /// Gate positions of the selection cylinder, sensor frame (assumed evenly spaced: R, 1/2, 3/4, 5).
  std::array<double, 4> gate_position_m = {0.010, 0.015, 0.020, 0.005};  // indexed by Gate
  double cylinder_area_m2 = 1.5e-4;                                      ///< assumed: for the flow drawn while moving
};

struct GateSelectionState {
  double sv1 = 0.0;  ///< switch valve 1 opening 0..1
  double sv2 = 0.0;
  double position_m = 0.010;
};

/// Gate selected by the two switch valves (Table 2.1), from their (continuous) openings.
Gate gate_from_switch_valves(bool sv1_on, bool sv2_on);
/// Target position of the selection rocker for the current valve openings: the four gate
/// positions blended bilinearly by the openings (exact at the corners).
double gate_target_position_m(const GateSelectionParams& p, double sv1, double sv2);
/// finger_in_neutral: the shift rail is in neutral (sleeve stage Free), so the finger can leave
/// its rail's slot. Otherwise the finger sits in the slot of an engaged or synchronizing rail and
/// the rocker cannot move (the gearbox's interlock; the slot's clearance is neglected): the TCU
/// may switch the valves early, the rocker follows once the sleeve is back in neutral.
GateSelectionState gate_selection_derivative(const GateSelectionParams& p, const GateSelectionState& x, bool sv1_on,
                                             bool sv2_on, bool finger_in_neutral);
/// Gate the shift finger currently sits in: the nearest gate position.
Gate nearest_gate(const GateSelectionParams& p, double position_m);
/// Flow the moving selection cylinder draws from the supply.
double gate_cylinder_flow_m3_s(const GateSelectionParams& p, double velocity_m_s);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_GATE_SELECTION_HPP
