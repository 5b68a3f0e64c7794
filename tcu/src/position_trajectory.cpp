#include "amtcal/tcu/position_trajectory.hpp"

#include "amtcal/tcu/scalar.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr float kMsPerS = 1000.0F;
constexpr uint32_t kElapsedMax = 0xFFFFFFFFU;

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

}  // namespace

void trajectory_init(TrajectoryState& state) {
  state.phase = TrajectoryPhase::Idle;
  state.elapsed_ms = 0U;
  state.direction = 1.0F;
  state.start_mm = 0.0F;
  state.speed_diff_start_rad_s = 0.0F;
}

void trajectory_start(TrajectoryState& state, float direction, float start_mm) {
  state.phase = TrajectoryPhase::PreSync;
  state.elapsed_ms = 0U;
  state.direction = (direction < 0.0F) ? -1.0F : 1.0F;
  state.start_mm = finite_or(start_mm, 0.0F);
  state.speed_diff_start_rad_s = 0.0F;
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
  TrajectoryPoint p{TrajectoryPhase::Done, end_mm, 0.0F, 0.0F};
  if (t <= t1) {
    const Blend b = quintic(state.start_mm, sync_mm, t, t1);
    p = TrajectoryPoint{TrajectoryPhase::PreSync, b.position, b.velocity_per_s, 0.0F};
  } else if (t <= (t1 + t2)) {
    if (state.phase != TrajectoryPhase::Sync) {
      state.speed_diff_start_rad_s = finite_or(speed_diff_rad_s, 0.0F);  // Fig. 3.7: ramp starts here
    }
    const float remaining = 1.0F - ((t - t1) / t2);
    p = TrajectoryPoint{TrajectoryPhase::Sync, sync_mm, 0.0F, state.speed_diff_start_rad_s * remaining};
  } else if (t <= (t1 + t2 + t3)) {
    const Blend b = quintic(sync_mm, end_mm, t - (t1 + t2), t3);
    p = TrajectoryPoint{TrajectoryPhase::PostSync, b.position, b.velocity_per_s, 0.0F};
  } else {
    // Done: hold the end position (initializer above).
  }
  state.phase = p.phase;
  return p;
}

}  // namespace tcu
}  // namespace amtcal
