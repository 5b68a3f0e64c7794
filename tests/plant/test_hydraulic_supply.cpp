// Fig. 2.4: with every valve off, the pump charges the accumulator to 51.2 bar, stops, and
// restarts when leakage has dropped the pressure below 28.8 bar. The supply component is
// integrated on its own with the project's CVODE wrapper; the pump switching is a root.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "amtcal/plant/hydraulic_supply.hpp"
#include "amtcal/plant/sundials_integrator.hpp"

using namespace amtcal::plant;

namespace {
struct SupplyRig final : OdeSystem {
  HydraulicSupplyParams p;
  PumpMode mode = PumpMode::On;
  int rhs(double, const double* x, double* d) override {
    d[0] = supply_pressure_rate_Pa_s(p, mode, x[0], {0.0});
    return 0;
  }
  void roots(double, const double* x, double* g) override { g[0] = pump_switch_root(p, mode, x[0]); }
};
}  // namespace

TEST(HydraulicSupply, PumpCyclesBetweenTheBangBangThresholds) {
  SupplyRig rig;
  Eigen::VectorXd x0(1);
  x0[0] = 22.0e5;  // Fig. 2.4 starts below the lower threshold
  IntegratorOptions o;
  o.absolute_tolerance = Eigen::VectorXd::Constant(1, 10.0);
  o.root_count = 1;
  SundialsIntegrator integ(rig, x0, 0.0, o);
  std::vector<double> switch_pressures_bar;
  std::vector<double> switch_times_s;
  double t = 0.0;
  double p_min = 1e9, p_max = 0.0;
  while (t < 3500.0) {  // the length of Fig. 2.4
    const IntegratorStep step = integ.advance_to(std::min(t + 5.0, 3500.0));
    ASSERT_NE(step.kind, IntegratorStep::Kind::Failure) << step.message;
    t = step.t_s;
    const double p = integ.state()[0];
    if (switch_pressures_bar.size() >= 1) {
      p_min = std::min(p_min, p);
      p_max = std::max(p_max, p);
    }
    if (step.kind == IntegratorStep::Kind::Root) {
      switch_pressures_bar.push_back(p * 1e-5);
      switch_times_s.push_back(t);
      rig.mode = pump_mode_after_root(rig.mode);
      integ.reinit(t, Eigen::VectorXd(integ.state()));
    }
  }
  // Several complete cycles: off at 51.2, on at 28.8, alternating.
  ASSERT_GE(switch_pressures_bar.size(), 5U);
  for (std::size_t k = 0; k < switch_pressures_bar.size(); ++k) {
    const double expected = k % 2 == 0 ? 51.2 : 28.8;
    EXPECT_NEAR(switch_pressures_bar[k], expected, 0.01) << "switch " << k;
  }
  // Once charged, the pressure never leaves the hysteresis band.
  EXPECT_GT(p_min * 1e-5, 28.8 - 0.01);
  EXPECT_LT(p_max * 1e-5, 51.2 + 0.01);
  // Charging is fast (pump 0.8 l/min), leak-down slow: the pump runs a small share of the time.
  const double on_time = switch_times_s[2] - switch_times_s[1];
  const double off_time = switch_times_s[1] - switch_times_s[0];
  EXPECT_LT(on_time, 0.1 * off_time);
}

TEST(HydraulicSupply, CapacitanceIsTheGasSpringAbovePrechargeAndTheLineBelow) {
  const HydraulicSupplyParams p;
  // Isothermal gas: dV/dp = V_g p0 / p² (absolute) above precharge.
  const double p_abs = 40.0e5 + p.atmosphere_Pa;
  const double p0_abs = p.precharge_Pa + p.atmosphere_Pa;
  const double expected = p.gas_volume_m3 * p0_abs / (p_abs * p_abs) + p.line_volume_m3 / p.bulk_modulus_Pa;
  EXPECT_NEAR(supply_capacitance_m3_Pa(p, 40.0e5), expected, 1e-6 * expected);
  EXPECT_NEAR(supply_capacitance_m3_Pa(p, 10.0e5), p.line_volume_m3 / p.bulk_modulus_Pa, 1e-20);
}
