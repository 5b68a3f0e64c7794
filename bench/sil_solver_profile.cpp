// Why a SiL shift costs what it costs in the plant (docs/MODEL.md §7): runs the default 1->2
// synchronizer-shift evaluation (thesis middle pick 92/182/84 ms, ASMC) once, recovers the plant
// inputs of every 1 ms step from the recorded duties, replays them on a plant restored from the
// same pre-shift state (bit-identical to the closed loop, checked) and prints, per trajectory
// phase (t1, t2, t3, tail), CVODE steps, RHS evaluations, Jacobians, error-test and convergence
// failures, roots, and which state limited the step (largest weighted local error of the last
// step of every ms), plus the size of the per-ms coil-voltage jumps.
//
//   amtcal-sil-solver-profile [--rtol R] [--atol-scale S] [--replay N] [--quiet] [--reinit]
//                             [--max-order Q] [--dirk TABLE] [--bdf] [--t T1 T2 T3]
//                             [--calibration FILE]
// --rtol/--atol-scale: SolverParams::relative_tolerance / absolute_tolerance_scale;
// --bdf: CVODE BDF instead of the default ARKODE ESDIRK; --dirk TABLE: ESDIRK with that ARKODE
// DIRK table id; --reinit: InputChange::Reinitialize; --max-order: BDF order limit;
// --t: trajectory durations in ms (default the middle pick 92 182 84); --calibration: an actuator
// calibration file (docs/TUNING.md) instead of the compiled-in default;
// --replay N: replay the recorded window N more times (for callgrind: the plant alone on the
// SiL inputs, `--toggle-collect='*replay_window*'`); SIL_PROFILE_TRACE=file writes time, sleeve
// position, seat acceleration and delta omega per ms.
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "amtcal/calib/cli/command_line.hpp"
#include "amtcal/calib/constants.hpp"
#include "amtcal/calib/formats/actuator_calibration_csv.hpp"
#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/trajectory_duration_range.hpp"
#include "amtcal/calib/sil/sil_coupling.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/plant/plant.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace {

using namespace amtcal;

const char* kStateNames[] = {"supply_p",
                             "pcv1_i",
                             "pcv1_x",
                             "pcv1_v",
                             "pcv1_p",
                             "pcv2_i",
                             "pcv2_x",
                             "pcv2_v",
                             "pcv2_p",
                             "sv1",
                             "sv2",
                             "gate_x",
                             "sleeve_x",
                             "sleeve_v",
                             "clutch_valve_i",
                             "clutch_piston_x",
                             "clutch_piston_v",
                             "clutch_p",
                             "engine_w",
                             "crank_twist",
                             "flywheel_w",
                             "disc_w",
                             "damper_twist",
                             "input_w",
                             "main_twist",
                             "output_w",
                             "secondary_twist",
                             "wheel_w",
                             "tyre_twist",
                             "vehicle_v"};

struct MsRecord {
  long steps = 0, rhs = 0, jac = 0, setups = 0, etf = 0, ncf = 0, roots = 0;
  int limiting = -1;
  double dv1 = 0.0, dv2 = 0.0;  // |coil voltage change| at this ms, V
  void add(const MsRecord& m) {
    steps += m.steps;
    rhs += m.rhs;
    jac += m.jac;
    setups += m.setups;
    etf += m.etf;
    ncf += m.ncf;
    roots += m.roots;
    dv1 += m.dv1;
    dv2 += m.dv2;
  }
};

// Kept out of line so callgrind can collect exactly this.
__attribute__((noinline)) double replay_window(plant::Plant& plant, const plant::PlantSnapshot& pre,
                                               const std::vector<plant::PlantInputs>& inputs,
                                               std::vector<MsRecord>* records, std::vector<double>* gear_mm) {
  plant.restore(pre);
  plant::SolverStats last = plant.solver_stats();
  double sum = 0.0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const plant::AdvanceResult r = plant.advance(inputs[k], calib::kStep_s);
    if (!r.ok()) {
      std::fprintf(stderr, "amtcal-sil-solver-profile: replay failed at %zu ms: %s\n", k, r.error().message.c_str());
      std::exit(amtcal::calib::cli::kExitRunFailed);
    }
    sum += r.outputs().gear_position_mm;
    if (gear_mm != nullptr) gear_mm->push_back(r.outputs().gear_position_mm);
    if (records != nullptr) {
      const plant::SolverStats s = plant.solver_stats();
      MsRecord m;
      m.steps = s.steps - last.steps;
      m.rhs = s.rhs_evaluations - last.rhs_evaluations;
      m.jac = s.jacobian_evaluations - last.jacobian_evaluations;
      m.setups = s.linear_solver_setups - last.linear_solver_setups;
      m.etf = s.error_test_failures - last.error_test_failures;
      m.ncf = s.convergence_failures - last.convergence_failures;
      m.roots = s.roots_found - last.roots_found;
      m.limiting = s.last_step_limiting_state;
      if (k > 0) {
        m.dv1 = std::abs(inputs[k].pcv1_voltage_V - inputs[k - 1].pcv1_voltage_V);
        m.dv2 = std::abs(inputs[k].pcv2_voltage_V - inputs[k - 1].pcv2_voltage_V);
      }
      records->push_back(m);
      last = s;
    }
  }
  return sum;
}

struct ProfileOptions {
  double rtol = -1.0, atol_scale = -1.0;
  int replays = 0;
  bool quiet = false, reinit = false, bdf = false;
  std::vector<double> t_ms{92.0, 182.0, 84.0};  // thesis middle pick
  int max_order = 0, dirk_table = 0;
  std::string calibration_path;
};

int profile(const ProfileOptions& o);

}  // namespace

int main(int argc, char** argv) {
  namespace cli = amtcal::calib::cli;
  CLI::App app{
      "amtcal-sil-solver-profile: where the SiL shift's plant time goes, per trajectory phase "
      "(docs/MODEL.md §7)"};
  ProfileOptions o;
  app.add_option("--rtol", o.rtol, "SolverParams::relative_tolerance (default: the plant's)")->check(cli::positive());
  app.add_option("--atol-scale", o.atol_scale, "SolverParams::absolute_tolerance_scale (default: the plant's)")
      ->check(cli::positive());
  app.add_option("--replay", o.replays, "replay the recorded window N more times (for callgrind)")
      ->check(CLI::Range(0, 100000));
  app.add_flag("--quiet", o.quiet, "no per-ms table");
  app.add_flag("--reinit", o.reinit, "InputChange::Reinitialize");
  app.add_flag("--bdf", o.bdf, "CVODE BDF instead of the default ARKODE ESDIRK");
  app.add_option("--max-order", o.max_order, "BDF order limit (0: the solver's)")->check(CLI::Range(0, 5));
  app.add_option("--dirk", o.dirk_table, "ESDIRK with this ARKODE DIRK table id (0: the default)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--t", o.t_ms, "trajectory durations t1 t2 t3, ms (default 92 182 84)")
      ->expected(3)
      ->check(cli::finite_range(amtcal::calib::kMinTrajectoryDuration_ms, amtcal::calib::kMaxTrajectoryDuration_ms));
  app.add_option("--calibration", o.calibration_path,
                 "actuator calibration file (docs/TUNING.md) instead of the compiled-in default")
      ->check(cli::input_file());
  return cli::run_main(app, argc, argv, [&o] { return profile(o); });
}

namespace {

int profile(const ProfileOptions& o) {
  plant::PlantParams params = plant::lupo_amt_parameters();
  if (o.rtol > 0.0) params.solver.relative_tolerance = o.rtol;
  if (o.atol_scale > 0.0) params.solver.absolute_tolerance_scale = o.atol_scale;
  if (o.reinit) params.solver.input_change = plant::SolverParams::InputChange::Reinitialize;
  if (o.max_order > 0) params.solver.max_order = o.max_order;
  if (o.bdf) params.solver.method = plant::IntegrationMethod::CvodeBdf;
  if (o.dirk_table > 0) {
    params.solver.method = plant::IntegrationMethod::ArkodeDirk;
    params.solver.dirk_table = o.dirk_table;
  }

  calib::SyncShiftRun run;
  run.t1_ms = o.t_ms[0];
  run.t2_ms = o.t_ms[1];
  run.t3_ms = o.t_ms[2];
  run.stop_once_evaluated = true;  // what the optimizers simulate
  if (!o.calibration_path.empty()) {
    run.calibration = calib::read_actuator_calibration_csv(o.calibration_path).calibration;  // durations: run's
  }
  calib::SyncShiftBench bench(params, calib::SyncBenchSetup{});  // settles the plant: after the input checks
  calib::TraceRecorder recorder({"trajectory_phase"});
  std::vector<plant::PlantInputs> inputs;  // what the closed loop advanced the plant with, step by step
  run.plant_input_observer = [&inputs](const plant::PlantInputs& u) { inputs.push_back(u); };
  const calib::SyncShiftResult res = bench.run(run, recorder);
  const calib::ShiftCriteria& c = res.criteria;
  std::printf("criteria: ok %d tsyn %.3f ms D %.5f jpos %.4f apos %.5f jneg %.4f wear %.6f J e_nrms %.4f %% gear %d\n",
              c.shift_ok ? 1 : 0, c.tsyn_ms, c.D_m_s3, c.jpos_m_s3, c.apos_m_s2, c.jneg_m_s3, c.wear_J.value_or(-1.0),
              c.e_nrms_pct.value_or(-1.0), res.final_engaged_gear);

  const auto column = [&recorder](const char* name) -> const std::vector<double>& {
    for (std::size_t i = 0; i < recorder.extra_names().size(); ++i) {
      if (recorder.extra_names()[i] == name) return recorder.extra_column(i);
    }
    std::fprintf(stderr, "amtcal-sil-solver-profile: no column %s in the trace\n", name);
    std::exit(amtcal::calib::cli::kExitRunFailed);
  };
  if (const char* dump = std::getenv("SIL_PROFILE_TRACE")) {
    const calib::ShiftTrace& tr = recorder.shift_trace();
    std::string text;
    for (std::size_t k = 0; k < tr.size(); ++k) {
      text += fmt::format("{:.3f} {:.6f} {:.6f} {:.6f}\n", tr.time_s[k], tr.gear_position_mm[k], tr.seat_accel_m_s2[k],
                          tr.sync_speed_difference_rad_s[k]);
    }
    calib::write_file_atomically(dump, text);
  }
  const std::vector<double>& phase = column("trajectory_phase");

  plant::Plant plant(params, plant::OperatingPoint::neutral_idle_standstill());
  std::vector<MsRecord> rec;
  std::vector<double> gear_mm;
  replay_window(plant, bench.pre_shift().plant, inputs, &rec, &gear_mm);
  const std::vector<double>& traced = recorder.shift_trace().gear_position_mm;
  double max_diff = 0.0;
  for (std::size_t k = 0; k < gear_mm.size(); ++k) max_diff = std::max(max_diff, std::abs(gear_mm[k] - traced[k + 1]));
  std::printf("replay vs closed loop: max |sleeve difference| %.3g mm over %zu ms\n", max_diff, gear_mm.size());

  // Phases from the TCU's trajectory phase (enum values) as recorded.
  std::map<int, std::vector<std::size_t>> by_phase;
  for (std::size_t k = 0; k < rec.size(); ++k) by_phase[static_cast<int>(phase[k])].push_back(k);
  std::printf("%-6s %5s %6s %6s %5s %6s %4s %4s %5s %7s %9s %9s  limiting states (ms count)\n", "phase", "ms", "steps",
              "st/ms", "rhs", "setups", "jac", "etf", "ncf", "roots", "|dV1|avg", "|dV2|avg");
  MsRecord total;
  for (const auto& [ph, ks] : by_phase) {
    MsRecord s;
    std::map<int, int> limit;
    for (std::size_t k : ks) {
      s.add(rec[k]);
      ++limit[rec[k].limiting];
    }
    total.add(s);
    const double n = static_cast<double>(ks.size());
    std::printf("%-6d %5zu %6ld %6.2f %5ld %6ld %4ld %4ld %5ld %7ld %9.3f %9.3f ", ph, ks.size(), s.steps,
                static_cast<double>(s.steps) / n, s.rhs, s.setups, s.jac, s.etf, s.ncf, s.roots, s.dv1 / n, s.dv2 / n);
    for (const auto& [idx, count] : limit) {
      std::printf(" %s:%d", idx >= 0 && idx < 30 ? kStateNames[idx] : "?", count);
    }
    std::printf("\n");
  }
  std::printf("total  %5zu %6ld %6.2f %5ld %6ld %4ld %4ld %5ld %7ld\n", rec.size(), total.steps,
              static_cast<double>(total.steps) / static_cast<double>(rec.size()), total.rhs, total.setups, total.jac,
              total.etf, total.ncf, total.roots);
  if (!o.quiet) {
    std::printf("per ms: k phase steps etf ncf roots limiting dV1 dV2\n");
    for (std::size_t k = 0; k < rec.size(); ++k) {
      const MsRecord& m = rec[k];
      std::printf("%zu %d %ld %ld %ld %ld %s %.3f %.3f\n", k, static_cast<int>(phase[k]), m.steps, m.etf, m.ncf,
                  m.roots, m.limiting >= 0 && m.limiting < 30 ? kStateNames[m.limiting] : "?", m.dv1, m.dv2);
    }
  }
  double sink = 0.0;
  for (int i = 0; i < o.replays; ++i) sink += replay_window(plant, bench.pre_shift().plant, inputs, nullptr, nullptr);
  if (o.replays > 0) std::printf("replayed %d times (%g)\n", o.replays, sink);
  const plant::SolverStats st = plant.solver_stats();
  std::printf("lifetime: steps %ld rhs %ld nli %ld jac %ld setups %ld etf %ld ncf %ld\n", st.steps, st.rhs_evaluations,
              st.nonlinear_iterations, st.jacobian_evaluations, st.linear_solver_setups, st.error_test_failures,
              st.convergence_failures);
  return 0;
}

}  // namespace
