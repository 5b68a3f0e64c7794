#include "stop_signals.hpp"

#include <atomic>
#include <stdexcept>
#include <string>

namespace amtcal::calib::app {
namespace {

// The one piece of process-wide mutable state: a signal handler can reach nothing else. A
// lock-free atomic is async-signal-safe to store in the handler ([support.signal]) and safe to
// read from the job's threads.
std::atomic<int> g_received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void on_stop_signal(int signal_number) { g_received_signal.store(signal_number); }

void install(int signal_number, struct sigaction& previous) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // second signal: default action (see header)
  if (::sigaction(signal_number, &action, &previous) != 0) {
    throw std::runtime_error("cannot install the handler for signal " + std::to_string(signal_number));
  }
}

}  // namespace

StopSignals::StopSignals() {
  g_received_signal.store(0);
  install(SIGINT, previous_int_);
  install(SIGTERM, previous_term_);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &previous_int_, nullptr);
  ::sigaction(SIGTERM, &previous_term_, nullptr);
}

int StopSignals::received() { return g_received_signal.load(); }

}  // namespace amtcal::calib::app
