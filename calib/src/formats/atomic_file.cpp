#include "amtcal/calib/formats/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace amtcal::calib {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int err) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(err));
}

// Owns a POSIX file descriptor (closed on every path out).
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  Fd fd(::mkstemp(tmpl.data()));
  if (fd.get() < 0) fail(path, "cannot create temporary file", errno);
  const std::filesystem::path tmp(tmpl);
  const auto discard = [&](const char* what, int err) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    fail(path, what, err);
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd.get(), content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      discard("write failed", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd.get()) != 0) discard("fsync failed", errno);
  // mkstemp creates 0600; results are meant to be shared like any other output file.
  if (::fchmod(fd.get(), 0644) != 0) discard("chmod failed", errno);
  if (::close(fd.release()) != 0) discard("close failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) discard("rename failed", errno);
}

}  // namespace amtcal::calib
