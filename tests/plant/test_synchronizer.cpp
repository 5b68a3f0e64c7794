// Synchronizer under a constant gearshift force (Fig. 2.16): the sleeve stage logic, eq. 2.8 /
// 2.9 torques and the elastic ring contact, driven by a constant force into 2nd gear, with the
// input side (J = 0.0057 kg·m², drag torque) against an output shaft held at constant speed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "amtcal/plant/constants.hpp"
#include "amtcal/plant/shift_actuator.hpp"
#include "amtcal/plant/sleeve_stages.hpp"
#include "amtcal/plant/sundials_integrator.hpp"

using namespace amtcal::plant;

namespace {

struct SyncRig final : OdeSystem {
  GearboxParams gb;
  ShiftActuatorParams actuator;  // detent (eq. 2.7) and bearing friction act as in the plant
  SleeveMode mode;
  double force_N = 150.0;
  double mass_kg = 0.9;
  double input_inertia = 0.0057;
  double drag_Nm = 0.5;
  double output_speed = 144.0 * 10.0 / 3.0 * kPi / 30.0;  // 144 1/min at the wheels, times 60/18
  int gear = 2;
  double ratio() const { return gear_ratio(gb, gear); }
  double to_input() const { return sync_torque_to_input_factor(gb.sync12, ratio()); }

  SleeveContext context(const double* x) const {
    SleeveContext c;
    c.travel_m = x[0];
    c.applied_force_N =
        force_N - detent_locking_force_N(actuator.detent, x[0], x[1]) - bearing_friction_N(actuator, x[1]);
    c.slip_at_input_rad_s = sync_slip_at_input_rad_s(ratio(), x[2], output_speed);
    c.gear = gear;
    if (mode.stage == SyncStage::Locking) {
      c.ring_contact_force_N = ring_contact_force_N(gb.travel, mode, x[0], x[1]);
      const double f = std::max(0.0, c.ring_contact_force_N);
      c.cone_capacity_Nm = sync_friction_torque_Nm(gb.sync12, f) * to_input();
      c.indexing_torque_Nm = sync_indexing_torque_Nm(gb.sync12, f) * to_input();
      c.stick_torque_Nm = drag_Nm;  // holds omega_1' = 0 against the drag (output speed fixed)
    }
    return c;
  }
  int rhs(double, const double* x, double* d) override {
    const SleeveContext c = context(x);
    double contact = mode.stage == SyncStage::Locking ? std::max(0.0, c.ring_contact_force_N) : 0.0;
    d[0] = mode.held ? 0.0 : x[1];
    d[1] = mode.held ? 0.0 : (c.applied_force_N - contact) / mass_kg;
    if (mode.stage == SyncStage::Engaged || (mode.stage == SyncStage::Locking && mode.cone_stuck)) {
      d[2] = 0.0;  // engaged or cone stuck: input side turns with the output
    } else {
      const double cone = mode.stage == SyncStage::Locking ? mode.lock_sign * c.cone_capacity_Nm : 0.0;
      d[2] = (cone - drag_Nm) / input_inertia;
    }
    return 0;
  }
  void roots(double, const double* x, double* g) override { sleeve_stage_roots(gb.travel, mode, context(x), g); }
};

struct StageRecord {
  SyncStage stage;
  double t_s;
  double slip_at_input_rad_s;
};
}  // namespace

TEST(Synchronizer, TorquesFollowEq2_8And2_9AndTheRingBlocks) {
  const GearboxParams gb;
  const double f = 200.0;
  // eq. 2.8: z_s F (d_e/2) mu_R / sin(alpha); triple cone: z_s d_e/2 = 3 × 0.030 m = 0.090 m.
  EXPECT_NEAR(sync_friction_torque_Nm(gb.sync12, f), 0.090 * f * 0.10 / std::sin(6.5 * kPi / 180.0), 1e-9);
  // eq. 2.9 with beta/2 = 55 deg, mu_Z = 0.08, d_cd = 76 mm.
  const double half = 55.0 * kPi / 180.0;
  EXPECT_NEAR(sync_indexing_torque_Nm(gb.sync12, f),
              f * 0.038 * (std::cos(half) - 0.08 * std::sin(half)) / (std::sin(half) + 0.08 * std::cos(half)), 1e-9);
  // Blocking condition T_R > T_Z for every synchronizer (else the ring would let the sleeve through unsynchronized).
  for (const SynchronizerParams* s : {&gb.sync12, &gb.sync34, &gb.sync5, &gb.sync_reverse}) {
    EXPECT_GT(sync_friction_torque_Nm(*s, f), sync_indexing_torque_Nm(*s, f));
  }
  EXPECT_EQ(sync_friction_torque_Nm(gb.sync12, -5.0), 0.0);
  // The slip at the input: the output speed seen through the gear minus the input speed.
  EXPECT_DOUBLE_EQ(sync_slip_at_input_rad_s(2.0, 100.0, 40.0), -20.0);
}

TEST(Synchronizer, FiveStagesInOrderUnderAConstantShiftForce) {
  SyncRig rig;
  Eigen::VectorXd x0(3);
  x0 << 0.0, 0.0, 1658.0 * kPi / 30.0;  // input shaft at 1st-gear speed, 1660 1/min (§6.2.1)
  IntegratorOptions o;
  o.absolute_tolerance = Eigen::Vector3d(1e-7, 1e-5, 1e-4);
  o.root_count = kSleeveRootCount;
  SundialsIntegrator integ(rig, x0, 0.0, o);
  std::vector<StageRecord> stages{{SyncStage::Free, 0.0, rig.context(x0.data()).slip_at_input_rad_s}};
  double t = 0.0;
  while (t < 0.4 && !(rig.mode.stage == SyncStage::Engaged && rig.mode.held)) {
    const IntegratorStep step = integ.advance_to(0.4);
    ASSERT_NE(step.kind, IntegratorStep::Kind::Failure) << step.message;
    t = step.t_s;
    if (step.kind != IntegratorStep::Kind::Root) continue;
    Eigen::VectorXd y = integ.state();
    for (int k = 0; k < kSleeveRootCount; ++k) {
      const int dir = integ.roots_found()[static_cast<std::size_t>(k)];
      if (dir == 0) continue;
      const SleeveContext before = rig.context(y.data());
      const SleeveTransition tr = sleeve_stage_transition(rig.gb.travel, rig.mode, before, k, dir);
      if (tr.impact) {
        y[0] = tr.set_travel_m;
        y[1] = 0.0;
      }
      if (tr.engaged_now) y[2] = rig.ratio() * rig.output_speed;  // dog teeth mesh: speeds equal
      if (tr.mode.stage != rig.mode.stage) {
        stages.push_back({tr.mode.stage, t, before.slip_at_input_rad_s});
      }
      rig.mode = tr.mode;
    }
    integ.reinit(t, y);
  }
  // Stages 0 -> 1 -> 2 -> 3 -> 4 -> 5, each exactly once.
  ::testing::Message trace;
  for (const StageRecord& r : stages) {
    trace << "stage " << static_cast<int>(r.stage) << " at " << r.t_s << " s, dw " << r.slip_at_input_rad_s << "; ";
  }
  SCOPED_TRACE(trace);
  ASSERT_EQ(stages.size(), 6U);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(static_cast<int>(stages[static_cast<std::size_t>(k)].stage), k);
  const StageRecord& locking = stages[2];
  const StageRecord& unlocking = stages[3];
  const StageRecord& engaging = stages[5];
  // Locking brings delta omega to zero ...
  EXPECT_LT(locking.slip_at_input_rad_s, -70.0);
  EXPECT_NEAR(unlocking.slip_at_input_rad_s, 0.0, 0.05);
  // ... in the time the cone torque needs (independent estimate: J |dw| / (T_R / i + drag)),
  // with the force on the ring = shift force − static detent force at the sync point (eq. 2.7:
  // F_spring tan(gamma) on the sine ramp of DetentParams, 3 mm of a 4 mm crest).
  const DetentParams& dp = rig.actuator.detent;
  const double phase = kPi * rig.gb.travel.sync_point_m / dp.crest_travel_m;
  const double lift = dp.max_ramp_slope * dp.crest_travel_m / kPi * (1.0 - std::cos(phase));
  const double ring_force =
      rig.force_N - (dp.pin_preload_N + dp.pin_stiffness_N_m * lift) * dp.max_ramp_slope * std::sin(phase);
  const double t_r = 0.090 * ring_force * 0.10 / std::sin(6.5 * kPi / 180.0);
  const double expected_lock_s =
      rig.input_inertia * std::abs(locking.slip_at_input_rad_s) / (t_r / rig.ratio() + rig.drag_Nm);
  EXPECT_NEAR(unlocking.t_s - locking.t_s, expected_lock_s, 0.1 * expected_lock_s);
  // ... and without the synchronizing torque the drag makes it grow again before engagement
  // (Fig. 2.16 "speed difference increases"): by drag / J over stages 3 and 4.
  const double expected_rise = rig.drag_Nm / rig.input_inertia * (engaging.t_s - unlocking.t_s);
  EXPECT_GT(engaging.slip_at_input_rad_s, 0.1);
  EXPECT_NEAR(engaging.slip_at_input_rad_s, expected_rise, 0.05 * expected_rise + 0.01);
}
