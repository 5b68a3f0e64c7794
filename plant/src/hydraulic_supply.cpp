#include "amtcal/plant/hydraulic_supply.hpp"

#include <cmath>

namespace amtcal::plant {

double supply_capacitance_m3_Pa(const HydraulicSupplyParams& p, double pressure_Pa) {
  const double line = p.line_volume_m3 / p.bulk_modulus_Pa;
  const double p_abs = pressure_Pa + p.atmosphere_Pa;
  const double p0_abs = p.precharge_Pa + p.atmosphere_Pa;
  if (p_abs <= p0_abs) return line;
  // Oil volume V = V_g (1 − (p0/p)^(1/n)) -> dV/dp = V_g p0^(1/n) / (n p^(1+1/n)).
  const double n = p.polytropic_exponent;
  const double gas = p.gas_volume_m3 * std::pow(p0_abs, 1.0 / n) / (n * std::pow(p_abs, 1.0 + 1.0 / n));
  return line + gas;
}

double supply_pressure_rate_Pa_s(const HydraulicSupplyParams& p, PumpMode mode, double pressure_Pa,
                                 const HydraulicSupplyInputs& u) {
  const double q_pump = mode == PumpMode::On ? p.pump_flow_m3_s : 0.0;
  const double q_leak = p.leakage_m3_s_Pa * pressure_Pa;
  return (q_pump - q_leak - u.valve_draw_m3_s) / supply_capacitance_m3_Pa(p, pressure_Pa);
}

double pump_switch_root(const HydraulicSupplyParams& p, PumpMode mode, double pressure_Pa) {
  // On: positive until the pressure reaches the off threshold. Off: positive until it falls below on.
  return mode == PumpMode::On ? p.pump_off_pressure_Pa - pressure_Pa : pressure_Pa - p.pump_on_pressure_Pa;
}

PumpMode pump_mode_after_root(PumpMode mode) { return mode == PumpMode::On ? PumpMode::Off : PumpMode::On; }

PumpMode initial_pump_mode(const HydraulicSupplyParams& p, double pressure_Pa) {
  return pressure_Pa < p.pump_off_pressure_Pa ? PumpMode::On : PumpMode::Off;
}

}  // namespace amtcal::plant
