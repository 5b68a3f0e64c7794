// Synchronizer position reference of thesis Fig. 3.1 and speed-difference reference of
// Fig. 3.7, sampled at the 1 ms step.
//   phase 1, pre-synchronization (t1): start -> sync position, quintic (minimum-jerk) blend
//   phase 2, synchronization (t2): hold at the sync position; the speed-difference reference
//            falls linearly from the value measured when the phase began to 0 at the end of t2.
//            The phase ends once |delta omega| has stayed below synchronized_speed_rad_s for
//            synchronized_hold_ms (the synchronizer is synchronized: waiting longer only lets drag
//            turn the speeds apart again before the dogs meet), at the latest after t2
//   phase 3, post-synchronization (t3): sync -> end position, quintic blend from where phase 2 ended
//   then hold at the end position (Done).
// So t2 is the duration of the speed-difference ramp the SMSC follows (how hard the cone brakes)
// and the longest synchronization the TCU waits for; a synchronizer that is synchronized earlier
// moves on earlier (docs/TCU_CONTROL.md, "Synchronization-aware phase change").
// Quintic blend p = p0 + (p1 - p0)(10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T: zero velocity
// and acceleration at both ends, so the reference has no steps in p, v or a (trackable by a
// mass driven by a force). Positions in the sensor frame (mm): sync = neutral + d * sync_offset,
// end = neutral + d * end_offset, with d = +1/-1 the direction of the gear being engaged.
// Durations are any value in [kTrajectoryMinDuration_ms, kTrajectoryMaxDuration_ms] = [1, 2000] ms,
// declared in tcu/calibration/schema.toml (the thesis optimizes 75..250 ms; the bench test of
// Fig. 3.33 used 200/500/400 ms).
#ifndef AMTCAL_TCU_POSITION_TRAJECTORY_HPP
#define AMTCAL_TCU_POSITION_TRAJECTORY_HPP

#include <cstdint>

#include "amtcal/tcu/schema/trajectory_limits_defaults.hpp"  // kTrajectoryMin/MaxDuration_ms

namespace amtcal {
namespace tcu {

enum class TrajectoryPhase : uint8_t { Idle = 0U, PreSync = 1U, Sync = 2U, PostSync = 3U, Done = 4U };

}  // namespace tcu
}  // namespace amtcal

// struct TrajectoryParams (positions and default durations), generated from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/trajectory_params_struct.hpp"

namespace amtcal {
namespace tcu {

struct TrajectoryState {
  TrajectoryPhase phase;
  uint32_t elapsed_ms;           ///< since start, saturating
  float direction;               ///< +1 or -1: sign of (end - neutral)
  float start_mm;                ///< where phase 1 begins
  float speed_diff_start_rad_s;  ///< delta omega latched when phase 2 began (Fig. 3.7)
  uint32_t synchronized_ms;      ///< consecutive phase-2 steps with |delta omega| below the threshold
  float post_sync_start_ms;      ///< elapsed time at which phase 3 began (valid from phase PostSync on)
};

struct TrajectoryPoint {
  TrajectoryPhase phase;
  float position_mm;       ///< s_syn,target
  float velocity_mm_s;     ///< its time derivative
  float speed_diff_rad_s;  ///< delta omega target (valid in phase Sync only, else 0)
};

void trajectory_init(TrajectoryState& state);

/// Starts a shift towards direction (+1 / -1, sign of end - neutral) from start_mm.
void trajectory_start(TrajectoryState& state, float direction, float start_mm);

/// Advances by one step (1 ms) and returns the reference for this step. speed_diff_rad_s is
/// the measured delta omega (eq. 3.4): latched at the start of phase 2, and watched during it
/// for the synchronization that ends the phase.
TrajectoryPoint trajectory_step(TrajectoryState& state, const TrajectoryParams& params, float speed_diff_rad_s);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_POSITION_TRAJECTORY_HPP
