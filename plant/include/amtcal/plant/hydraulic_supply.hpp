// Hydraulic supply (thesis §2.1.1, Fig. 2.2-2.4): a motor pump under bang-bang control charges
// a gas accumulator; leakage and the valves draw from it. The pump is a mode with hysteresis:
// it stops when the pressure reaches 51.2 bar and restarts below 28.8 bar (both are events).
// Pressures are gauge pressures in Pa.
#ifndef AMTCAL_PLANT_HYDRAULIC_SUPPLY_HPP
#define AMTCAL_PLANT_HYDRAULIC_SUPPLY_HPP

#include <cstdint>

namespace amtcal::plant {

struct HydraulicSupplyParams {
  double pump_off_pressure_Pa = 51.2e5;   ///< thesis §2.1.1 / Fig. 2.4
  double pump_on_pressure_Pa = 28.8e5;    ///< thesis §2.1.1 / Fig. 2.4
  double pump_flow_m3_s = 0.8e-3 / 60.0;  ///< SPEC §3.9: 0.8 l/min (assumed constant-displacement motor pump)
  double gas_volume_m3 = 0.2e-3;          ///< SPEC §3.9: accumulator gas volume 0.2 l
  double precharge_Pa = 26.0e5;           ///< SPEC §3.9: gas precharge 26 bar (gauge)
  double polytropic_exponent = 1.0;       ///< assumed isothermal: charge and leak-down take seconds to minutes
  double atmosphere_Pa = 1.013e5;         ///< gas law needs absolute pressure
  double line_volume_m3 = 30.0e-6;        ///< assumed: pump, filter, lines to the valve block (30 cm³)
  double bulk_modulus_Pa = 1200.0e6;      ///< K_c, Table A.2
  /// Laminar internal leakage of pump check valve and valve block (assumed): makes the
  /// pressure fall from 51.2 to 28.8 bar in about 10 min with every valve off (Fig. 2.4 shows
  /// cycles of that order over 3500 s).
  double leakage_m3_s_Pa = 3.0e-14;
};

enum class PumpMode : std::uint8_t { Off = 0, On = 1 };

struct HydraulicSupplyInputs {
  double valve_draw_m3_s = 0.0;  ///< net flow taken by all valves (PCV1/2, clutch valve, gate cylinder)
};

/// Hydraulic capacitance dV/dp (m³/Pa) at a gauge pressure: accumulator gas spring (only above
/// precharge, where oil is in the accumulator) plus compressibility of the line volume.
double supply_capacitance_m3_Pa(const HydraulicSupplyParams& p, double pressure_Pa);

/// dp/dt of the accumulator pressure: (q_pump − q_leak − q_valves) / C(p).
double supply_pressure_rate_Pa_s(const HydraulicSupplyParams& p, PumpMode mode, double pressure_Pa,
                                 const HydraulicSupplyInputs& u);

/// Root function of the pump hysteresis: crosses zero at the threshold that ends the current mode.
double pump_switch_root(const HydraulicSupplyParams& p, PumpMode mode, double pressure_Pa);

/// Pump mode after its root fired.
PumpMode pump_mode_after_root(PumpMode mode);

/// Pump mode for a given initial pressure (pump running while charging to the upper threshold).
PumpMode initial_pump_mode(const HydraulicSupplyParams& p, double pressure_Pa);

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_HYDRAULIC_SUPPLY_HPP
