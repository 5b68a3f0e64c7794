// Fig. 2.7 / eq. 2.4: step currents applied at 0.05 s to a PCV feeding a closed chamber.
// Below i0 ≈ 600 mA no output; above it the pressure overshoots, oscillates and settles at
// Po = c_m (i − i0) / A_slider. The valve is integrated on its own (supply 45 bar, chamber of
// the shift cylinder at neutral), end stops are roots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "amtcal/plant/pressure_control_valve.hpp"
#include "amtcal/plant/sundials_integrator.hpp"

using namespace amtcal::plant;

namespace {

struct PcvRig final : OdeSystem {
  PcvParams p;
  StopMode stop = StopMode::AtLower;
  double voltage_V = 0.0;
  PcvInputs inputs() const { return {voltage_V, 45.0e5, 0.0, 11.3e-6, 0.0}; }
  static PcvState state(const double* x) { return {x[0], x[1], x[2], x[3]}; }
  int rhs(double, const double* x, double* d) override {
    const PcvState s = pcv_derivative(p, stop, state(x), inputs());
    d[0] = s.current_A;
    d[1] = s.position_m;
    d[2] = s.velocity_m_s;
    d[3] = s.output_pressure_Pa;
    return 0;
  }
  void roots(double, const double* x, double* g) override {
    end_stop_roots(p.stops, stop, x[1], pcv_net_force_N(p, state(x), inputs()), g);
  }
};

// Pressure trace (bar, one sample per ms) for a current step at 0.05 s; 0.15 s in total.
std::vector<double> step_response_bar(double current_A) {
  PcvRig rig;
  Eigen::VectorXd x0(4);
  x0 << 0.0, rig.p.stops.lower_m, 0.0, 0.0;
  IntegratorOptions o;
  o.absolute_tolerance = Eigen::Vector4d(1e-4, 1e-7, 1e-4, 50.0);
  o.root_count = 2;
  SundialsIntegrator integ(rig, x0, 0.0, o);
  std::vector<double> trace;
  for (int k = 0; k < 150; ++k) {
    if (k == 50) {
      rig.voltage_V = current_A * rig.p.coil_resistance_Ohm;  // steady coil current = the step value
      integ.reinit(integ.time_s(), Eigen::VectorXd(integ.state()));
    }
    const double t_end = (k + 1) * 1e-3;
    for (int events = 0; events < 50; ++events) {
      const IntegratorStep step = integ.advance_to(t_end);
      EXPECT_NE(step.kind, IntegratorStep::Kind::Failure) << step.message;
      if (step.kind != IntegratorStep::Kind::Root) break;
      Eigen::VectorXd y = integ.state();
      const int index = integ.roots_found()[0] != 0 ? 0 : 1;
      if (integ.roots_found()[static_cast<std::size_t>(index)] > 0) continue;
      const EndStopTransition tr = end_stop_transition(rig.p.stops, rig.stop, index,
                                                       pcv_net_force_N(rig.p, PcvRig::state(y.data()), rig.inputs()));
      if (tr.impact) {
        y[1] = tr.impact_position_m;
        y[2] = 0.0;
      }
      rig.stop = tr.mode;
      integ.reinit(step.t_s, y);
    }
    trace.push_back(integ.state()[3] * 1e-5);
  }
  return trace;
}

}  // namespace

TEST(PressureControlValve, NoOutputBelowTheNullCurrent) {
  for (double i : {0.4, 0.6}) {
    const std::vector<double> p = step_response_bar(i);
    EXPECT_LT(*std::max_element(p.begin(), p.end()), 0.05) << i << " A";
  }
}

TEST(PressureControlValve, StepResponsesOvershootOscillateAndSettleOnEq2_4) {
  const PcvParams params;
  for (double i : {0.8, 1.0, 1.2, 1.4}) {
    const std::vector<double> p = step_response_bar(i);
    const double target = params.converter_constant_N_A * (i - params.null_current_A) / params.slider_area_m2 * 1e-5;
    // Overshoot after the step.
    const double peak = *std::max_element(p.begin() + 50, p.end());
    EXPECT_GT(peak, 1.1 * target) << i << " A";
    // Oscillation: the pressure crosses its final value several times after the peak.
    int crossings = 0;
    for (std::size_t k = 51; k < p.size(); ++k) crossings += (p[k - 1] - target) * (p[k] - target) < 0.0 ? 1 : 0;
    EXPECT_GE(crossings, 3) << i << " A";
    // Settled on eq. 2.4 by the end (last 10 ms): within 0.5 bar + 5 %. The remaining offset
    // is the spring and flow force at the small opening that feeds the chamber leakage.
    for (std::size_t k = 140; k < p.size(); ++k) EXPECT_NEAR(p[k], target, 0.5 + 0.05 * target) << i << " A";
    EXPECT_NEAR(pcv_steady_pressure_Pa(params, i) * 1e-5, target, 1e-9);
  }
}

TEST(PressureControlValve, CavitationKeepsTheVoidVolumeResolvableByTheSolver) {
  // Below the cavitation knee the chamber pressure stands for the void in the chamber:
  // d(void) = V dp / K(p). A pressure error of the solver's absolute tolerance for the PCV
  // chambers (50 Pa, PlantModel::absolute_tolerances) must stand for a negligible void, here
  // < 0.1 % of the chamber volume, at every pressure the chamber can reach; otherwise a
  // rounding-level overshoot into the knee leaves a void no valve flow refills (the chamber
  // stayed at -1 bar with the supply port open in the SiL shift 100/233/100 ms).
  const PcvParams p;
  constexpr double kTolerance_Pa = 50.0;
  for (double bar = 2.0; bar >= -3.0; bar -= 0.01) {
    const double k = effective_bulk_modulus_Pa(p.bulk_modulus_Pa, bar * 1e5);
    EXPECT_LT(kTolerance_Pa / k, 1e-3) << bar << " bar";
  }
  // Above the knee the oil keeps its bulk modulus (K_c, Table A.2) to 0.1 %.
  for (double bar : {-0.5, 0.0, 10.0, 50.0}) {
    EXPECT_NEAR(effective_bulk_modulus_Pa(p.bulk_modulus_Pa, bar * 1e5), p.bulk_modulus_Pa, 1e-3 * p.bulk_modulus_Pa);
  }
  // Integrated exactly (fine Euler here), a chamber expanded by 2 % of its volume with no inflow
  // and compressed back by the same volume returns to its start pressure: the void is what the
  // volume change made it, no more.
  constexpr double kVolume_m3 = 5e-6;
  constexpr double kDt_s = 1e-7;
  double po = 0.5e5;
  for (int pass = 0; pass < 2; ++pass) {
    const double rate_m3_s = (pass == 0 ? 1.0 : -1.0) * 0.02 * kVolume_m3 / 0.01;  // over 10 ms
    for (int k = 0; k < 100000; ++k) {
      po -= effective_bulk_modulus_Pa(p.bulk_modulus_Pa, po) / kVolume_m3 * rate_m3_s * kDt_s;
    }
    if (pass == 0) {
      EXPECT_LT(po, -0.7e5);  // it did cavitate
    }
  }
  EXPECT_NEAR(po, 0.5e5, 0.05e5);
}
