// An LCM log (lcm-logger's event format) turned into a shift trace: every plant_state
// becomes one sample; the TCU columns (sync_request, gear_position_ref_mm) come from the
// latest tcu_state at or before the sample's time_s (sample and hold).
#ifndef AMTCAL_BUS_LCM_LOG_TRACE_HPP
#define AMTCAL_BUS_LCM_LOG_TRACE_HPP

#include <cstddef>
#include <filesystem>

#include "amtcal/calib/quality/shift_trace.hpp"

namespace amtcal::bus {

struct LogTrace {
  calib::ShiftTrace trace;
  std::size_t plant_messages = 0;   ///< plant_state events decoded
  std::size_t tcu_messages = 0;     ///< tcu_state events decoded
  std::size_t other_events = 0;     ///< events on other channels (ignored)
  std::size_t dropped_samples = 0;  ///< plant samples before the first tcu_state, or not after the previous one in time
};

/// Rules: plant samples must be in increasing time_s order (an out-of-order or repeated
/// sample is dropped and counted); when the log holds any tcu_state, plant samples before
/// the first one are dropped (their TCU columns are unknown) and sync_request is written;
/// gear_position_ref_mm is written only when every joined tcu_state carries a valid one.
/// The log is read whole and every event header is checked against the bytes that follow (a
/// length beyond the end of the file, a bad sync word or channel length is an error, not a
/// crash). Throws calib::InputError naming the file, the event and its byte offset for an
/// unreadable or malformed log, or a message that does not decode (wrong type or fingerprint on
/// a known channel).
LogTrace read_lcm_log_trace(const std::filesystem::path& log_path);

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_LCM_LOG_TRACE_HPP
