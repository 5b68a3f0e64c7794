#include "amtcal/bus/lcm_log_trace.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "amtcal/bus/lcm_channels.hpp"
#include "amtcal_lcm/plant_state.hpp"
#include "amtcal_lcm/tcu_state.hpp"

namespace amtcal::bus {
namespace {

template <typename Message>
Message decode_event(const lcm::LogEvent& event, const std::filesystem::path& path) {
  Message m;
  if (m.decode(event.data, 0, event.datalen) < 0) {
    throw std::runtime_error(path.string() + ": event " + std::to_string(event.eventnum) + " on channel " +
                             event.channel + " does not decode as " + Message::getTypeName() +
                             " (other type or fingerprint)");
  }
  return m;
}

struct PlantSample {
  amtcal_lcm::plant_state plant;
  std::optional<amtcal_lcm::tcu_state> tcu;  ///< latest tcu_state at or before plant.time_s
};

}  // namespace

LogTrace read_lcm_log_trace(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": no such file");
  lcm::LogFile log(path.string(), "r");
  if (!log.good()) throw std::runtime_error(path.string() + ": cannot open as an LCM log");

  LogTrace out;
  std::vector<PlantSample> samples;
  std::optional<amtcal_lcm::tcu_state> latest_tcu;
  // Events are in log order; a tcu_state logged after a plant_state of the same time still
  // belongs to it, so the join compares times, not only the order.
  std::vector<amtcal_lcm::tcu_state> tcu_messages;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    if (e->channel == kPlantStateChannel) {
      samples.push_back(PlantSample{decode_event<amtcal_lcm::plant_state>(*e, path), std::nullopt});
      ++out.plant_messages;
    } else if (e->channel == kTcuStateChannel) {
      tcu_messages.push_back(decode_event<amtcal_lcm::tcu_state>(*e, path));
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
