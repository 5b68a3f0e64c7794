// How often a shift's sleeve locked on the synchronizer ring, from the plant's stage sequence
// (plant/sleeve_stages.hpp: 0 free, 1 pre-synchronizing, 2 locking, 3 unlocking, 4 meshing,
// 5 engaged; repeats merged). A clean shift locks once; more means the sleeve lifted off the ring
// during the synchronization and hit it again (docs/TCU_CONTROL.md).
#ifndef AMTCAL_CALIB_SIL_RING_LOCKS_HPP
#define AMTCAL_CALIB_SIL_RING_LOCKS_HPP

#include <vector>

namespace amtcal::calib {

/// The stages after the last time the sleeve was free in neutral (empty if it never was): the
/// engagement of the target gear, without the old gear's disengagement before it.
std::vector<int> engagement_stages(const std::vector<int>& stages);

/// Locks on the ring (stage 2 entered from stage 1) in the engagement.
int ring_locks_in_engagement(const std::vector<int>& stages);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SIL_RING_LOCKS_HPP
