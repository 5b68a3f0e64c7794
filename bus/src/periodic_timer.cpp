#include "amtcal/bus/periodic_timer.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace amtcal::bus {
namespace {

constexpr int64_t kNsPerS = 1000000000;

timespec to_timespec(int64_t ns) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / kNsPerS);
  t.tv_nsec = static_cast<long>(ns % kNsPerS);
  return t;
}

}  // namespace

int64_t monotonic_now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<int64_t>(t.tv_sec) * kNsPerS + t.tv_nsec;
}

std::string set_realtime(int priority) {
  if (priority <= 0) return "SCHED_OTHER (default)";
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) return std::string("mlockall failed: ") + std::strerror(errno);
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) return std::string("SCHED_FIFO refused: ") + std::strerror(errno);
  return "SCHED_FIFO priority " + std::to_string(priority) + ", memory locked";
}

PeriodicTimer::PeriodicTimer(int64_t period_ns) : period_ns_(period_ns) {}

void PeriodicTimer::reserve(std::size_t cycles) {
  period_error_us_.reserve(cycles);
  latency_us_.reserve(cycles);
}

void PeriodicTimer::start() {
  next_release_ns_ = monotonic_now_ns() + period_ns_;
  last_wake_ns_ = -1;
}

bool PeriodicTimer::wait_next() {
  bool on_time = true;
  const int64_t entry_ns = monotonic_now_ns();
  if (entry_ns > next_release_ns_) {
    // The work overran the release: a deadline miss. Skip to the next release in the
    // future instead of running the missed cycles back to back.
    on_time = false;
    ++misses_;
    // Every release at or before entry passes without a cycle.
    const int64_t passed = (entry_ns - next_release_ns_) / period_ns_ + 1;
    skipped_ += static_cast<uint64_t>(passed);
    next_release_ns_ += passed * period_ns_;
  }
  const timespec release = to_timespec(next_release_ns_);
  // EINTR: sleep again towards the same absolute release (bounded: signals are rare).
  for (int attempt = 0; attempt < 1000; ++attempt) {
    if (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &release, nullptr) != EINTR) break;
  }
  const int64_t wake_ns = monotonic_now_ns();
  latency_us_.add(double(wake_ns - next_release_ns_) / 1000.0);
  if (last_wake_ns_ >= 0) period_error_us_.add(std::abs(double(wake_ns - last_wake_ns_ - period_ns_)) / 1000.0);
  last_wake_ns_ = wake_ns;
  next_release_ns_ += period_ns_;
  ++cycles_;
  return on_time;
}

}  // namespace amtcal::bus
