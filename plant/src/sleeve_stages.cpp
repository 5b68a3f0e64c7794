#include "amtcal/plant/sleeve_stages.hpp"

#include <cmath>

namespace amtcal::plant {
namespace {

// Static friction of the cone: slightly above its sliding capacity. A cone whose delta omega
// reaches zero sticks if the torque it must hold is below this factor times the capacity, and a
// stuck cone breaks loose only above it. Without static friction a cone that had to hold 0.999-1x
// its capacity (tests/calib/data/tune_failure_cone_stick_slip.csv) or 1.0002x
// (tune_failure_cone_reversal_200_100_80.csv) was sent slipping, delta omega barely moved (the
// friction and the torque it must hold are equal to 0.1 %) and the event fired again within
// 40 ns: > 200 mode changes in one ms, both found by GA tuning. Sticking, the break-loose
// function starts at or above zero and the cone leaves only decisively.
constexpr double kConeBreakawayFactor = 1.001;

// Delta omega "reaches zero" this far past it: right after the cone broke loose delta omega is
// still zero (no zero start), and it is the difference of two ~100-300 rad/s states whose
// integration error is ~1e-2 rad/s (1e-6 would be within that noise). 1e-4 rad/s is
// still nothing physically.
constexpr double kZeroSpeedOffset_rad_s = 1e-4;

}  // namespace

double ring_contact_force_N(const SleeveTravelParams& p, const SleeveMode& mode, double travel_m, double velocity_m_s) {
  const double side = static_cast<double>(mode.side);
  return p.ring_contact_stiffness_N_m * (side * travel_m - p.sync_point_m) +
         p.ring_contact_damping_N_s_m * side * velocity_m_s;
}

void sleeve_stage_roots(const SleeveTravelParams& p, const SleeveMode& mode, const SleeveContext& c, double* g) {
  // Every threshold is offset by kEps in the direction that keeps the function positive right
  // after the transition that put the sleeve exactly on it (an event function that starts at
  // zero would let CVODE miss the next crossing).
  constexpr double kEps = 1e-7;
  // Held against a rigid stop: released only when pulled back by more than this (a sleeve
  // resting in the stop with no force at all must not start on a zero root function).
  constexpr double kReleaseForce_N = 0.5;
  const double d = static_cast<double>(mode.side) * c.travel_m;
  const double pressing = sleeve_pressing_force_N(mode, c);
  g[0] = 1.0;
  g[1] = 1.0;
  g[2] = 1.0;
  switch (mode.stage) {
    case SyncStage::Free:
      g[0] = d + kEps;                     // side change when x crosses zero
      g[1] = p.neutral_band_m + kEps - d;  // leaves neutral
      break;
    case SyncStage::PreSynchronizing:
      if (mode.held) {
        g[0] = pressing + kReleaseForce_N;  // blocked (no gear on this side): released when the force turns back
      } else {
        g[0] = d - p.neutral_band_m + kEps;  // back into neutral
        g[1] = p.sync_point_m + kEps - d;    // reaches the ring
      }
      break;
    case SyncStage::Locking:
      g[0] = d - p.sync_point_m + kEps;  // sleeve leaves the ring (the contact force is clipped at 0 before)
      if (mode.cone_stuck) {
        g[1] = kConeBreakawayFactor * c.cone_capacity_Nm - std::abs(c.stick_torque_Nm);  // cone breaks loose again
        g[2] = std::abs(c.stick_torque_Nm) - c.indexing_torque_Nm;                       // ring no longer blocks
      } else {
        // delta omega reaches zero (offset: after the cone broke loose it starts at zero)
        g[1] = static_cast<double>(mode.lock_sign) * c.slip_at_input_rad_s + kZeroSpeedOffset_rad_s;
      }
      break;
    case SyncStage::Unlocking:
      g[0] = d - p.sync_point_m + kEps;   // back behind the ring
      g[1] = p.ring_passed_m + kEps - d;  // through the ring toothing
      break;
    case SyncStage::Meshing:
      g[0] = d - p.ring_passed_m + kEps;
      g[1] = p.dog_contact_m + kEps - d;  // meets the gear's clutch toothing
      break;
    case SyncStage::Engaged:
      if (mode.held) {
        g[0] = pressing + kReleaseForce_N;  // at the end stop: released when the force pulls back
      } else {
        g[0] = d - p.dog_contact_m + kEps;  // out of the gear's toothing: disengaged
        g[1] = p.end_stop_m + kEps - d;     // end stop
      }
      break;
  }
}

SleeveTransition sleeve_stage_transition(const SleeveTravelParams& p, const SleeveMode& mode, const SleeveContext& c,
                                         int index, int direction) {
  SleeveTransition t;
  t.mode = mode;
  // Every root above is "positive while the stage holds", so only falling crossings matter.
  if (direction > 0) return t;
  const double pressing = sleeve_pressing_force_N(mode, c);
  const auto side_d = [&mode](double d) { return static_cast<double>(mode.side) * d; };
  switch (mode.stage) {
    case SyncStage::Free:
      if (index == 0) {
        t.mode.side = -mode.side;
      } else if (index == 1) {
        t.mode.stage = SyncStage::PreSynchronizing;
      }
      break;
    case SyncStage::PreSynchronizing:
      if (mode.held) {
        if (index == 0) t.mode.held = false;
      } else if (index == 0) {
        t.mode.stage = SyncStage::Free;
      } else if (index == 1) {
        if (c.gear == 0) {
          t.impact = true;  // nothing to shift into on this side: rigid mechanical block
          t.set_travel_m = side_d(p.sync_point_m);
          t.mode.held = pressing > 0.0;
        } else if (std::abs(c.slip_at_input_rad_s) > p.synchronous_tolerance_rad_s) {
          t.mode.stage = SyncStage::Locking;  // the ring blocks (elastic contact): stage 2
          t.mode.lock_sign = c.slip_at_input_rad_s > 0.0 ? 1 : -1;
        } else {
          t.mode.stage = SyncStage::Unlocking;  // already synchronous: the ring does not block
        }
      }
      break;
    case SyncStage::Locking: {
      const double need = std::abs(c.stick_torque_Nm);
      const int need_sign = c.stick_torque_Nm > 0.0 ? 1 : -1;
      const auto unlock = [&t](SyncStage next) {
        t.mode.stage = next;
        t.mode.held = false;
        t.mode.lock_sign = 0;
        t.mode.cone_stuck = false;
      };
      if (index == 0) {
        unlock(SyncStage::PreSynchronizing);  // pulled back off the ring
      } else if (!mode.cone_stuck && index == 1) {
        // delta omega reached zero.
        if (need < c.indexing_torque_Nm) {
          unlock(SyncStage::Unlocking);
        } else if (need < kConeBreakawayFactor * c.cone_capacity_Nm) {
          t.mode.cone_stuck = true;  // it can hold (static friction, see kConeBreakawayFactor)
        } else {
          t.mode.lock_sign = need_sign;  // the cone cannot hold: it slips on the other way
        }
      } else if (mode.cone_stuck && index == 1) {
        t.mode.cone_stuck = false;
        t.mode.lock_sign = need_sign;
      } else if (mode.cone_stuck && index == 2) {
        unlock(SyncStage::Unlocking);
      }
      break;
    }
    case SyncStage::Unlocking:
      t.mode.stage = index == 1 ? SyncStage::Meshing : SyncStage::PreSynchronizing;
      break;
    case SyncStage::Meshing:
      if (index == 1) {
        t.mode.stage = SyncStage::Engaged;
        t.engaged_now = true;
      } else {
        t.mode.stage = SyncStage::Unlocking;
      }
      break;
    case SyncStage::Engaged:
      if (mode.held) {
        if (index == 0) t.mode.held = false;
      } else if (index == 0) {
        t.mode.stage = SyncStage::Meshing;  // disengaged
      } else if (index == 1) {
        t.impact = true;
        t.set_travel_m = side_d(p.end_stop_m);
        t.mode.held = pressing > 0.0;
      }
      break;
  }
  return t;
}

}  // namespace amtcal::plant
