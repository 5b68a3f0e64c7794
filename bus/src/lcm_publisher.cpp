#include "amtcal/bus/lcm_publisher.hpp"

#include <chrono>
#include <stdexcept>

#include "amtcal/bus/lcm_channels.hpp"

namespace amtcal::bus {

int64_t lcm_utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

LcmPublisher::LcmPublisher(const std::string& url) : url_(url) {
  if (url.empty()) {
    throw std::invalid_argument("LCM URL is empty: give one explicitly (LCM's default is UDP multicast)");
  }
  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) {
    throw std::runtime_error("cannot open LCM URL '" + url + "'");
  }
}

template <typename Message>
bool LcmPublisher::publish_on(const char* channel, Message& message) {
  if (message.utime == 0) message.utime = lcm_utime_now();
  bool ok = false;
  try {  // a node loop never sees an exception (encoding allocates)
    ok = lcm_->publish(channel, &message) == 0;
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) ++failures_;
  return ok;
}

bool LcmPublisher::publish(amtcal_lcm::plant_state message) { return publish_on(kPlantStateChannel, message); }
bool LcmPublisher::publish(amtcal_lcm::tcu_state message) { return publish_on(kTcuStateChannel, message); }
bool LcmPublisher::publish(amtcal_lcm::shift_event message) { return publish_on(kShiftEventChannel, message); }
bool LcmPublisher::publish(amtcal_lcm::shift_quality message) { return publish_on(kShiftQualityChannel, message); }

}  // namespace amtcal::bus
