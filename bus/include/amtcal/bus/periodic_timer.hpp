// A fixed-period loop clock on CLOCK_MONOTONIC: absolute deadlines (clock_nanosleep with
// TIMER_ABSTIME), so sleeping never accumulates drift. A cycle whose work ends after the
// next release time is a deadline miss; the timer then skips the releases it missed rather
// than running a burst of late cycles.
#ifndef AMTCAL_BUS_PERIODIC_TIMER_HPP
#define AMTCAL_BUS_PERIODIC_TIMER_HPP

#include <cstdint>
#include <string>

#include "amtcal/bus/period_stats.hpp"

namespace amtcal::bus {

/// CLOCK_MONOTONIC in nanoseconds.
int64_t monotonic_now_ns();

/// For a node's 1 ms loop: priority > 0 locks memory and asks for SCHED_FIFO at that priority
/// (both need privileges); returns what took effect, or why not, for the node's report.
std::string set_realtime(int priority);

class PeriodicTimer {
 public:
  explicit PeriodicTimer(int64_t period_ns);

  /// The first release is one period from now.
  void start();
  /// Sleeps until the next release and records its timing; returns false if the previous
  /// cycle overran it (a deadline miss: the release had already passed on entry).
  bool wait_next();

  uint64_t cycles() const { return cycles_; }
  uint64_t deadline_misses() const { return misses_; }
  /// Releases that passed during overruns without a cycle of their own.
  uint64_t skipped_releases() const { return skipped_; }
  /// |actual period - nominal|, microseconds, from the second cycle on.
  const SampleStats& period_error_us() const { return period_error_us_; }
  /// wake-up time - release time, microseconds.
  const SampleStats& latency_us() const { return latency_us_; }
  void reserve(std::size_t cycles);

 private:
  int64_t period_ns_;
  int64_t next_release_ns_ = 0;
  int64_t last_wake_ns_ = -1;
  uint64_t cycles_ = 0, misses_ = 0, skipped_ = 0;
  SampleStats period_error_us_, latency_us_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_PERIODIC_TIMER_HPP
