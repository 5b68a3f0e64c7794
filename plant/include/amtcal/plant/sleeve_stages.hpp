// The five synchronizer stages of thesis §2.1.2 (Fig. 2.13, 2.16) as modes of the gearshift
// sleeve, with event (root) functions for every stage change:
//   0 Free             sleeve in the neutral band
//   1 PreSynchronizing sleeve travels towards the ring (free motion)
//   2 Locking          ring blocks the sleeve at the sync point (elastic contact); friction torque T_R (eq. 2.8)
//                      brings the speed difference to zero. At delta omega = 0 the cone sticks
//                      if it can hold the torque the two sides need (else it slips on the other
//                      way); the ring stops blocking once that torque is below the indexing
//                      torque T_Z (eq. 2.9)
//   3 Unlocking        T_R vanishes, the ring turns back and lets the sleeve teeth pass
//   4 Meshing          sleeve moves freely to the gear's clutch toothing; no synchronizing torque,
//                      so drag makes delta omega grow again (the "second bump")
//   5 Engaged          sleeve teeth in the gear's toothing: the gear carries torque; the sleeve
//                      runs on to the end stop
// The travel d is measured from neutral towards the side the sleeve is on (d = side · x).
#ifndef AMTCAL_PLANT_SLEEVE_STAGES_HPP
#define AMTCAL_PLANT_SLEEVE_STAGES_HPP

#include "amtcal/plant/gearbox.hpp"
#include "amtcal/plant/plant_io.hpp"

namespace amtcal::plant {

struct SleeveMode {
  SyncStage stage = SyncStage::Free;
  int side = 1;             ///< +1 towards PCV1's gears (2nd/4th), −1 towards PCV2's (1st/3rd/5th/R)
  bool held = false;        ///< held rigidly: at the end stop, or blocked where a gate has no gear
  int lock_sign = 0;        ///< sign of delta omega while the cone slips (fixed until it next reaches zero)
  bool cone_stuck = false;  ///< locking with delta omega = 0 held by static cone friction
};

/// What the stage logic needs to know about the sleeve and its synchronizer.
struct SleeveContext {
  double travel_m = 0.0;             ///< x
  double applied_force_N = 0.0;      ///< F_cylinder − F_locking − F_bf (sleeve coordinates)
  double slip_at_input_rad_s = 0.0;  ///< sync_slip_at_input_rad_s of the synchronizer on the sleeve's side
  int gear = 0;                      ///< gear on the sleeve's side in the current gate (0: none)
  double cone_capacity_Nm = 0.0;     ///< T_R (eq. 2.8) at the pressing force, referred to the input shaft
  double indexing_torque_Nm = 0.0;   ///< T_Z (eq. 2.9) at the pressing force, referred to the input shaft
  double stick_torque_Nm = 0.0;      ///< cone torque that would keep delta omega constant (input shaft)
  double ring_contact_force_N =
      0.0;  ///< k delta + c delta' of the ring contact (negative while rebounding; clipped at 0 where applied)
};

/// Force of the elastic ring contact for a travel and speed (unclipped: negative = separating).
double ring_contact_force_N(const SleeveTravelParams& p, const SleeveMode& mode, double travel_m, double velocity_m_s);

constexpr int kSleeveRootCount = 3;

/// Root functions (kSleeveRootCount values), each positive while the stage holds.
void sleeve_stage_roots(const SleeveTravelParams& p, const SleeveMode& mode, const SleeveContext& c, double* g);

/// Outcome of a stage event.
struct SleeveTransition {
  SleeveMode mode;
  bool impact = false;  ///< the sleeve hit a contact: set velocity to zero and position to set_travel_m
  double set_travel_m = 0.0;
  bool engaged_now = false;  ///< the gear just engaged (reset the dog-clutch twist)
};

/// Stage change after root `index` fired with direction `direction` (+1 rising, −1 falling).
SleeveTransition sleeve_stage_transition(const SleeveTravelParams& p, const SleeveMode& mode, const SleeveContext& c,
                                         int index, int direction);

/// The pressing force of the sleeve on a rigid stop: side · applied force (positive = into the gear).
inline double sleeve_pressing_force_N(const SleeveMode& mode, const SleeveContext& c) {
  return static_cast<double>(mode.side) * c.applied_force_N;
}

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SLEEVE_STAGES_HPP
