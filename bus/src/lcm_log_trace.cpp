#include "amtcal/bus/lcm_log_trace.hpp"

#include <lcm/lcm.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal_lcm/plant_state.hpp"
#include "amtcal_lcm/tcu_state.hpp"

namespace amtcal::bus {
namespace {

// lcm-logger's event format (LCM's eventlog.c), every integer big-endian:
//   uint32 sync 0xEDA1DA01, int64 event number, int64 timestamp (us), int32 channel length,
//   int32 data length, then the channel name and the data.
// The log is read here, not through liblcm's reader, so every header is checked against the
// bytes the file really holds before anything is decoded: a damaged or hostile header (a
// length of 2 GiB, a negative one) is an input error naming the event and its byte offset.
constexpr std::uint32_t kLogSync = 0xEDA1DA01U;
constexpr std::size_t kEventHeaderBytes = 28;

struct LogEvent {
  std::int64_t eventnum = 0;
  std::string channel;
  const std::uint8_t* data = nullptr;
  std::int32_t datalen = 0;
};

std::uint64_t big_endian(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8U) | p[i];
  return v;
}

class LogReader {
 public:
  explicit LogReader(const std::filesystem::path& path) : name_(path.string()), bytes_(calib::read_input_file(path)) {}

  /// The next event, nullopt at the end of the file; InputError for a malformed one.
  std::optional<LogEvent> next() {
    if (offset_ == bytes_.size()) return std::nullopt;
    const std::size_t left = bytes_.size() - offset_;
    const auto* p = reinterpret_cast<const std::uint8_t*>(bytes_.data()) + offset_;
    if (left < kEventHeaderBytes) {
      fail(std::to_string(left) + " bytes left, less than an event header (" + std::to_string(kEventHeaderBytes) + ")");
    }
    if (big_endian(p, 4) != kLogSync) fail("no LCM log sync word 0xEDA1DA01 (not an LCM log, or damaged)");
    LogEvent e;
    e.eventnum = static_cast<std::int64_t>(big_endian(p + 4, 8));
    const auto channel_len = static_cast<std::int32_t>(big_endian(p + 20, 4));
    e.datalen = static_cast<std::int32_t>(big_endian(p + 24, 4));
    if (channel_len <= 0 || channel_len > LCM_MAX_CHANNEL_NAME_LENGTH) {
      fail("channel length " + std::to_string(channel_len) + " outside 1 .. " +
           std::to_string(LCM_MAX_CHANNEL_NAME_LENGTH));
    }
    const std::size_t body_left = left - kEventHeaderBytes;
    if (e.datalen < 0 || static_cast<std::size_t>(channel_len) + static_cast<std::size_t>(e.datalen) > body_left) {
      fail("header claims " + std::to_string(channel_len) + " bytes of channel and " + std::to_string(e.datalen) +
           " bytes of data, the file holds " + std::to_string(body_left) + " more (truncated or damaged)");
    }
    e.channel.assign(bytes_, offset_ + kEventHeaderBytes, static_cast<std::size_t>(channel_len));
    e.data = p + kEventHeaderBytes + channel_len;
    offset_ += kEventHeaderBytes + static_cast<std::size_t>(channel_len) + static_cast<std::size_t>(e.datalen);
    ++index_;
    return e;
  }

  const std::string& name() const { return name_; }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw calib::InputError(name_, 0, 0, "",
                            "event " + std::to_string(index_ + 1) + " at byte " + std::to_string(offset_) + ": " + why);
  }

  std::string name_;
  std::string bytes_;
  std::size_t offset_ = 0;
  std::size_t index_ = 0;
};

template <typename Message>
Message decode_event(const LogEvent& event, const std::string& file) {
  Message m;
  if (m.decode(event.data, 0, event.datalen) < 0) {
    throw calib::InputError(file, 0, 0, "",
                            "event " + std::to_string(event.eventnum) + " on channel " + event.channel +
                                " does not decode as " + Message::getTypeName() + " (other type or fingerprint)");
  }
  return m;
}

struct PlantSample {
  amtcal_lcm::plant_state plant;
  std::optional<amtcal_lcm::tcu_state> tcu;  ///< latest tcu_state at or before plant.time_s
};

}  // namespace

LogTrace read_lcm_log_trace(const std::filesystem::path& path) {
  LogReader log(path);

  LogTrace out;
  std::vector<PlantSample> samples;
  std::optional<amtcal_lcm::tcu_state> latest_tcu;
  // Events are in log order; a tcu_state logged after a plant_state of the same time still
  // belongs to it, so the join compares times, not only the order.
  std::vector<amtcal_lcm::tcu_state> tcu_messages;
  for (std::optional<LogEvent> e = log.next(); e; e = log.next()) {
    if (e->channel == kPlantStateChannel) {
      samples.push_back(PlantSample{decode_event<amtcal_lcm::plant_state>(*e, log.name()), std::nullopt});
      ++out.plant_messages;
    } else if (e->channel == kTcuStateChannel) {
      tcu_messages.push_back(decode_event<amtcal_lcm::tcu_state>(*e, log.name()));
      ++out.tcu_messages;
    } else {
      ++out.other_events;
    }
  }

  // Sample and hold over time: for each plant sample the last tcu_state with time_s <= its
  // time (both sequences in log order, tcu times non-decreasing as the TCU publishes them).
  std::size_t next_tcu = 0;
  for (PlantSample& s : samples) {
    while (next_tcu < tcu_messages.size() && tcu_messages[next_tcu].time_s <= s.plant.time_s) {
      latest_tcu = tcu_messages[next_tcu];
      ++next_tcu;
    }
    s.tcu = latest_tcu;
  }

  const bool with_tcu = !tcu_messages.empty();
  bool all_refs_valid = with_tcu;
  calib::ShiftTrace& tr = out.trace;
  for (const PlantSample& s : samples) {
    if (with_tcu && !s.tcu.has_value()) {
      ++out.dropped_samples;
      continue;
    }
    if (!tr.time_s.empty() && !(s.plant.time_s > tr.time_s.back())) {
      ++out.dropped_samples;
      continue;
    }
    tr.time_s.push_back(s.plant.time_s);
    tr.gear_position_mm.push_back(s.plant.gear_position_mm);
    tr.sync_speed_difference_rad_s.push_back(s.plant.sync_speed_difference_rad_s);
    tr.seat_accel_m_s2.push_back(s.plant.seat_accel_m_s2);
    tr.sync_friction_torque_Nm.push_back(s.plant.sync_friction_torque_Nm);
    tr.engine_speed_rpm.push_back(s.plant.engine_speed_rpm);
    tr.input_shaft_speed_rpm.push_back(s.plant.input_shaft_speed_rpm);
    if (with_tcu) {
      tr.sync_request.push_back(s.tcu->sync_request ? 1.0 : 0.0);
      all_refs_valid = all_refs_valid && s.tcu->gear_position_ref_valid;
      tr.gear_position_ref_mm.push_back(s.tcu->gear_position_ref_mm);
    }
  }
  if (!all_refs_valid) tr.gear_position_ref_mm.clear();
  return out;
}

}  // namespace amtcal::bus
