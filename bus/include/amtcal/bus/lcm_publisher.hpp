// Publishes amtcal telemetry on an explicit LCM URL (memq://, file:///x.lcmlog?mode=w,
// tcpq://127.0.0.1:PORT, ...). There is no default URL: LCM's own default is UDP multicast,
// which must never be used by accident (docs/BUSES.md).
#ifndef AMTCAL_BUS_LCM_PUBLISHER_HPP
#define AMTCAL_BUS_LCM_PUBLISHER_HPP

#include <cstdint>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "amtcal_lcm/plant_state.hpp"
#include "amtcal_lcm/shift_event.hpp"
#include "amtcal_lcm/shift_quality.hpp"
#include "amtcal_lcm/tcu_state.hpp"

namespace amtcal::bus {

/// Microseconds since the Unix epoch (LCM's utime convention).
int64_t lcm_utime_now();

class LcmPublisher {
 public:
  /// Throws std::invalid_argument for an empty URL and std::runtime_error (naming the URL)
  /// when LCM cannot open it.
  explicit LcmPublisher(const std::string& url);

  const std::string& url() const { return url_; }

  /// Each publishes on its channel (lcm_channels.hpp), stamping utime when it is 0.
  /// Returns false when LCM reports a failure; never throws.
  bool publish(amtcal_lcm::plant_state message);
  bool publish(amtcal_lcm::tcu_state message);
  bool publish(amtcal_lcm::shift_event message);
  bool publish(amtcal_lcm::shift_quality message);

  uint64_t failures() const { return failures_; }

  /// The underlying LCM instance (subscribing in tests and tools).
  lcm::LCM& lcm() { return *lcm_; }

 private:
  template <typename Message>
  bool publish_on(const char* channel, Message& message);

  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
  uint64_t failures_ = 0;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_LCM_PUBLISHER_HPP
