#include "amtcal/tcu/position_trajectory.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr float kMsPerS = 1000.0F;
constexpr uint32_t kElapsedMax = 0xFFFFFFFFU;
constexpr float kHoldMax_ms = 1000.0F;  // far beyond the schema's range; keeps the cast bounded

struct Blend {
  float position;
  float velocity_per_s;
};

/// Quintic minimum-jerk blend from p0 to p1 over duration_ms, at time t_ms in [0, duration].
Blend quintic(float p0, float p1, float t_ms, float duration_ms) {
  const float tau = clamp(t_ms / duration_ms, 0.0F, 1.0F);
  const float tau2 = tau * tau;
  const float tau3 = tau2 * tau;
  const float shape = tau3 * (10.0F + (tau * (-15.0F + (6.0F * tau))));
  const float shape_rate = 30.0F * tau2 * (1.0F + (tau * (-2.0F + tau)));  // d shape / d tau
  const float span = p1 - p0;
  return Blend{p0 + (span * shape), span * shape_rate * kMsPerS / duration_ms};
}

float duration(float t_ms) {
  return clamp(finite_or(t_ms, kTrajectoryMinDuration_ms), kTrajectoryMinDuration_ms, kTrajectoryMaxDuration_ms);
}

/// The hold time in whole steps, at least one: a synchronization must be seen to end phase 2.
float hold_ms(float configured_ms) { return clamp(finite_or(configured_ms, 1.0F), 1.0F, kHoldMax_ms); }

}  // namespace

void trajectory_init(TrajectoryState& state) {
  state.phase = TrajectoryPhase::Idle;
  state.elapsed_ms = 0U;
  state.direction = 1.0F;
  state.start_mm = 0.0F;
  state.speed_diff_start_rad_s = 0.0F;
  state.synchronized_ms = 0U;
  state.post_sync_start_ms = 0.0F;
}

void trajectory_start(TrajectoryState& state, float direction, float start_mm) {
  state.phase = TrajectoryPhase::PreSync;
  state.elapsed_ms = 0U;
  state.direction = (direction < 0.0F) ? -1.0F : 1.0F;
  state.start_mm = finite_or(start_mm, 0.0F);
  state.speed_diff_start_rad_s = 0.0F;
  state.synchronized_ms = 0U;
  state.post_sync_start_ms = 0.0F;
}

TrajectoryPoint trajectory_step(TrajectoryState& state, const TrajectoryParams& params, float speed_diff_rad_s) {
  const float sync_mm = params.neutral_mm + (state.direction * params.sync_offset_mm);
  const float end_mm = params.neutral_mm + (state.direction * params.end_offset_mm);
  const float t1 = duration(params.t1_ms);
  const float t2 = duration(params.t2_ms);
  const float t3 = duration(params.t3_ms);
  if (state.phase == TrajectoryPhase::Idle) {
    return TrajectoryPoint{TrajectoryPhase::Idle, state.start_mm, 0.0F, 0.0F};
  }
  if (state.elapsed_ms < kElapsedMax) {
    ++state.elapsed_ms;
  }
  const float t = static_cast<float>(state.elapsed_ms);
  const bool before_post_sync = (state.phase == TrajectoryPhase::PreSync) || (state.phase == TrajectoryPhase::Sync);
  if (before_post_sync && (t <= t1)) {
    const Blend b = quintic(state.start_mm, sync_mm, t, t1);
    state.phase = TrajectoryPhase::PreSync;
    return TrajectoryPoint{TrajectoryPhase::PreSync, b.position, b.velocity_per_s, 0.0F};
  }
  if (before_post_sync) {
    const float measured_rad_s = finite_or(speed_diff_rad_s, 0.0F);
    if (state.phase != TrajectoryPhase::Sync) {
      state.speed_diff_start_rad_s = measured_rad_s;  // Fig. 3.7: ramp starts here
      state.synchronized_ms = 0U;
    }
    const bool synchronized = state.synchronized_ms >= static_cast<uint32_t>(hold_ms(params.synchronized_hold_ms));
    if ((t <= (t1 + t2)) && !synchronized) {
      if (abs_f(measured_rad_s) < finite_or(params.synchronized_speed_rad_s, 0.0F)) {
        ++state.synchronized_ms;
      } else {
        state.synchronized_ms = 0U;
      }
      const float remaining = 1.0F - ((t - t1) / t2);
      state.phase = TrajectoryPhase::Sync;
      return TrajectoryPoint{TrajectoryPhase::Sync, sync_mm, 0.0F, state.speed_diff_start_rad_s * remaining};
    }
    // Phase 3 begins with this step: synchronized (the previous step was the last of phase 2),
    // or t2 has passed (at t1 + t2, as the durations say).
    state.post_sync_start_ms = synchronized ? (t - 1.0F) : (t1 + t2);
  }
  TrajectoryPoint p{TrajectoryPhase::Done, end_mm, 0.0F, 0.0F};
  const float t_post = t - state.post_sync_start_ms;
  if ((state.phase != TrajectoryPhase::Done) && (t_post <= t3)) {
    const Blend b = quintic(sync_mm, end_mm, t_post, t3);
    p = TrajectoryPoint{TrajectoryPhase::PostSync, b.position, b.velocity_per_s, 0.0F};
  } else {
    // Done: hold the end position (initializer above).
  }
  state.phase = p.phase;
  return p;
}

}  // namespace tcu
}  // namespace amtcal
