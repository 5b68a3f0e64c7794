// Stopping a long job (tune, optimize, campaign) at a safe point. The jobs do not know about
// signals: they poll a StopPoll at their safe points (between generations, between operating
// points, before swapping the output directory in) and, when it answers a signal number,
// clean up what they made (a temporary directory) and throw Interrupted. amtcal-calib's
// SIGINT/SIGTERM handler (calib/app/stop_signals.hpp) is what answers in the executable.
#ifndef AMTCAL_CALIB_JOBS_STOP_REQUEST_HPP
#define AMTCAL_CALIB_JOBS_STOP_REQUEST_HPP

#include <functional>
#include <stdexcept>
#include <string>

namespace amtcal::calib::jobs {

/// 0: go on; otherwise the number of the signal that asked the job to stop.
using StopPoll = std::function<int()>;

/// A job stopped at a safe point on request. what(): one line saying where it stopped and
/// what was kept (no "error" wording: nothing failed).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& what) : std::runtime_error(what), signal_(signal_number) {}
  int signal_number() const { return signal_; }

 private:
  int signal_;
};

/// The signal a StopPoll reports, 0 for an empty poll.
inline int stop_requested(const StopPoll& poll) { return poll ? poll() : 0; }

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_STOP_REQUEST_HPP
