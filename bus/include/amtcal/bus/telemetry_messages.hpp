// Converters from amtcal's in-memory types to the LCM telemetry messages (bus/lcm/*.lcm)
// and back where a reader needs it. Pure functions; utime is left to the publisher.
#ifndef AMTCAL_BUS_TELEMETRY_MESSAGES_HPP
#define AMTCAL_BUS_TELEMETRY_MESSAGES_HPP

#include <optional>

#include "amtcal/calib/quality/shift_quality.hpp"
#include "amtcal/plant/plant_io.hpp"
#include "amtcal/tcu/tcu.hpp"
#include "amtcal_lcm/plant_state.hpp"
#include "amtcal_lcm/shift_quality.hpp"
#include "amtcal_lcm/tcu_state.hpp"

namespace amtcal::bus {

/// The shift-trace channels of tcu_state that tcu_step does not expose in TcuOutputs or
/// TcuState (yet): the caller (SiL, node) supplies them from the actuator command.
struct TcuShiftTelemetry {
  bool sync_request = false;                   ///< the TCU requests synchronization
  std::optional<double> gear_position_ref_mm;  ///< position reference, sensor frame
};

amtcal_lcm::plant_state to_lcm(const plant::PlantOutputs& plant);

/// time_s: the step's time (simulation or node clock).
amtcal_lcm::tcu_state to_lcm(const tcu::TcuOutputs& outputs, const tcu::TcuState& state, const TcuShiftTelemetry& shift,
                             double time_s);

amtcal_lcm::shift_quality to_lcm(const calib::ShiftCriteria& criteria);

/// The inverse of to_lcm(PlantOutputs): every field, bit for bit.
plant::PlantOutputs from_lcm(const amtcal_lcm::plant_state& message);

/// The inverse of to_lcm(ShiftCriteria).
calib::ShiftCriteria from_lcm(const amtcal_lcm::shift_quality& message);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_TELEMETRY_MESSAGES_HPP
