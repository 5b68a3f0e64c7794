// SIGINT/SIGTERM for amtcal-calib's long jobs (tune, optimize, campaign): the first signal only
// sets a flag (the handler does nothing else, so it is async-signal-safe) and the job stops at
// its next safe point (jobs/stop_request.hpp), removes its temporary directory and leaves the
// output directory as it was; amtcal-calib then exits 128 + signal (130 SIGINT, 143 SIGTERM;
// calib/cli/command_line.hpp).
// The handler is installed with SA_RESETHAND: a second identical signal, while the job still
// runs to its safe point, gets the default action and ends the process at once.
#ifndef AMTCAL_CALIB_APP_STOP_SIGNALS_HPP
#define AMTCAL_CALIB_APP_STOP_SIGNALS_HPP

#include <signal.h>

#include "amtcal/calib/jobs/stop_request.hpp"

namespace amtcal::calib::app {

/// Installs the handlers for its lifetime (one at a time), restores the previous ones after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal received so far (SIGINT or SIGTERM), 0 if none.
  static int received();
  /// A poll for the jobs.
  static jobs::StopPoll poll() {
    return [] { return received(); };
  }

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace amtcal::calib::app

#endif  // AMTCAL_CALIB_APP_STOP_SIGNALS_HPP
