#include "amtcal/calib/formats/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "amtcal/calib/formats/input_error.hpp"

namespace amtcal::calib {
namespace {

std::string cannot_read(int err) { return std::string("cannot read: ") + std::strerror(err); }

// Owns the descriptor; problem is "" once the file is open and not a directory.
struct OpenedInput {
  explicit OpenedInput(const std::filesystem::path& path) : fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd < 0) {
      problem = cannot_read(errno);
      return;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
      problem = cannot_read(errno);
    } else if (S_ISDIR(st.st_mode)) {
      problem = "is a directory";
    }
  }
  ~OpenedInput() {
    if (fd >= 0) ::close(fd);
  }
  OpenedInput(const OpenedInput&) = delete;
  OpenedInput& operator=(const OpenedInput&) = delete;

  int fd;
  std::string problem;
};

}  // namespace

std::string input_file_problem(const std::filesystem::path& path) { return OpenedInput(path).problem; }

std::string read_input_file(const std::filesystem::path& path) {
  const OpenedInput in(path);
  if (!in.problem.empty()) throw InputError(path.string(), 0, 0, "", in.problem);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(in.fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path.string(), 0, 0, "", cannot_read(errno));
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace amtcal::calib
