#include "amtcal/bus/can_log.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

namespace amtcal::bus {

std::string candump_log_line(const CanWireFrame& frame, int64_t stamp_us, const std::string& interface_name,
                             CanLogDirection direction) {
  const int64_t s = stamp_us / 1000000;
  const int64_t us = stamp_us % 1000000;
  std::string line = fmt::format("({}.{:06d}) {} ", s, us, interface_name);
  // candump prints error frames with their 29-bit-wide class mask like an extended identifier.
  if ((frame.can_id & (CAN_EFF_FLAG | CAN_ERR_FLAG)) != 0U) {
    line += fmt::format("{:08X}", frame.can_id & (CAN_EFF_MASK | CAN_ERR_FLAG));
  } else {
    line += fmt::format("{:03X}", frame.can_id & CAN_SFF_MASK);
  }
  if (frame.fd) {
    line += fmt::format("##{:X}", frame.fd_flags & 0xFU);
  } else {
    line += '#';
    if ((frame.can_id & CAN_RTR_FLAG) != 0U) {
      line += 'R';
      if (frame.len > 0U && frame.len <= CAN_MAX_DLEN) line += fmt::format("{:X}", frame.len);  // requested DLC
    }
  }
  if ((frame.can_id & CAN_RTR_FLAG) == 0U || frame.fd) {
    for (uint8_t i = 0; i < frame.len && i < frame.data.size(); ++i) line += fmt::format("{:02X}", frame.data[i]);
  }
  line += direction == CanLogDirection::Sent ? " T\n" : " R\n";
  return line;
}

std::unique_ptr<CandumpLog> CandumpLog::open(const std::string& path, std::string interface_name, std::string& error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    error = fmt::format("{}: cannot create the CAN log: {}", path, std::strerror(errno));
    return nullptr;
  }
  // Line buffered: every frame reaches the file with its own write(2) (see the header).
  std::setvbuf(f, nullptr, _IOLBF, 256);
  return std::unique_ptr<CandumpLog>(new CandumpLog(f, path, std::move(interface_name)));
}

CandumpLog::CandumpLog(std::FILE* file, std::string path, std::string interface_name)
    : file_(file), path_(std::move(path)), interface_name_(std::move(interface_name)) {}

CandumpLog::~CandumpLog() { std::fclose(file_); }

void CandumpLog::write(const CanWireFrame& frame, CanLogDirection direction) {
  const int64_t now_us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  const std::string line = candump_log_line(frame, now_us, interface_name_, direction);
  if (std::fputs(line.c_str(), file_) < 0) {
    ++write_failures_;
  } else {
    ++frames_;
  }
}

CanStatus LoggingCanChannel::write(const CanWireFrame& frame, std::chrono::milliseconds timeout) {
  const CanStatus s = inner_.write(frame, timeout);
  if (s.ok()) log_.write(frame, CanLogDirection::Sent);
  return s;
}

CanStatus LoggingCanChannel::read(CanWireFrame& frame, std::chrono::milliseconds timeout) {
  const CanStatus s = inner_.read(frame, timeout);
  if (s.ok()) log_.write(frame, CanLogDirection::Received);
  return s;
}

}  // namespace amtcal::bus
