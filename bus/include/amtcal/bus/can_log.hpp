// CAN logs in candump's log format (what `candump -L` writes and `canplayer`, python-can's
// CanutilsLogReader and cantools' log parser read), one frame per line:
//   (1766400000.123456) socketpair 200#5A03000000000000 T
// wall-clock seconds with microseconds, the interface name, id#data (3 hex digits for 11-bit,
// 8 for 29-bit identifiers; id##F<data> for CAN FD with its flags nibble, id#R for a remote
// frame), and the direction, T sent / R received (the optional direction field of the format,
// which python-can and cantools read and canplayer ignores).
//
// The file is appended line by line, each line one write(2), instead of being written to a
// temporary and renamed at the end: a log is most wanted after a run that crashed or was
// killed, and a renamed-at-exit log would then not exist. A crashed run leaves every frame up to
// the crash in whole lines. The cost is one system call per frame (~7 frames per ms here).
#ifndef AMTCAL_BUS_CAN_LOG_HPP
#define AMTCAL_BUS_CAN_LOG_HPP

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/can_wire_frame.hpp"

namespace amtcal::bus {

enum class CanLogDirection { Sent, Received };

/// One log line (with the newline) for a frame at `stamp_us` microseconds since the epoch.
std::string candump_log_line(const CanWireFrame& frame, int64_t stamp_us, const std::string& interface_name,
                             CanLogDirection direction);

class CandumpLog {
 public:
  /// Creates (truncates) the file; on failure returns null and sets `error` to one line naming
  /// the file and the reason.
  static std::unique_ptr<CandumpLog> open(const std::string& path, std::string interface_name, std::string& error);
  ~CandumpLog();
  CandumpLog(const CandumpLog&) = delete;
  CandumpLog& operator=(const CandumpLog&) = delete;

  /// Appends the frame stamped with the wall clock now.
  void write(const CanWireFrame& frame, CanLogDirection direction);
  uint64_t frames() const { return frames_; }
  /// Lines that could not be written (disk full, I/O error).
  uint64_t write_failures() const { return write_failures_; }
  const std::string& path() const { return path_; }

 private:
  CandumpLog(std::FILE* file, std::string path, std::string interface_name);
  std::FILE* file_;
  std::string path_, interface_name_;
  uint64_t frames_ = 0, write_failures_ = 0;
};

/// A channel that logs every frame written successfully (sent) and every frame read (received)
/// on the channel it wraps. Not thread-safe: one node loop uses it.
class LoggingCanChannel : public CanChannel {
 public:
  LoggingCanChannel(CanChannel& inner, CandumpLog& log) : inner_(inner), log_(log) {}
  CanStatus write(const CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  CanStatus read(CanWireFrame& frame, std::chrono::milliseconds timeout) override;
  bool fd_enabled() const override { return inner_.fd_enabled(); }

 private:
  CanChannel& inner_;
  CandumpLog& log_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_CAN_LOG_HPP
