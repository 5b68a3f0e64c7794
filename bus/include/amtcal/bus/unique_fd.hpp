// Owns a file descriptor: closed exactly once, movable, not copyable.
#ifndef AMTCAL_BUS_UNIQUE_FD_HPP
#define AMTCAL_BUS_UNIQUE_FD_HPP

#include <unistd.h>

#include <utility>

namespace amtcal::bus {

class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd() { reset(); }
  UniqueFd(UniqueFd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_UNIQUE_FD_HPP
