#include "amtcal/calib/formats/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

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

/// The output directory as an absolute path without a trailing separator ("out/" names "out").
std::filesystem::path normal_target(const std::filesystem::path& out_dir) {
  std::filesystem::path t = std::filesystem::absolute(out_dir).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  return t;
}

/// dst becomes a copy of src that shares the files' data: directories are recreated, files
/// hard-linked (copied where the file system has no hard links), symbolic links copied.
void carry(const std::filesystem::path& src, const std::filesystem::path& dst) {
  namespace fs = std::filesystem;
  const fs::file_status st = fs::symlink_status(src);
  if (fs::is_symlink(st)) {
    fs::copy_symlink(src, dst);
  } else if (fs::is_directory(st)) {
    fs::create_directory(dst, src);
    for (const fs::directory_entry& e : fs::directory_iterator(src)) carry(e.path(), dst / e.path().filename());
  } else {
    std::error_code ec;
    fs::create_hard_link(src, dst, ec);
    if (ec) fs::copy_file(src, dst);
  }
}

void sync_directory(const std::filesystem::path& dir) {
  const Fd fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY));
  if (fd.get() >= 0) (void)::fsync(fd.get());  // durability only; the swap itself has happened
}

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

std::string OutputSet::staging_prefix(const std::filesystem::path& out_dir) {
  return "." + normal_target(out_dir).filename().string() + ".tmp-";
}

OutputSet::OutputSet(const std::filesystem::path& out_dir, std::vector<std::string> owned)
    : target_(normal_target(out_dir)), owned_(std::move(owned)) {
  std::filesystem::create_directories(target_.parent_path());
  std::string tmpl = (target_.parent_path() / (staging_prefix(target_) + "XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) fail(target_, "cannot create the staging directory", errno);
  staging_ = tmpl;
  // mkdtemp creates 0700; the outputs are meant to be shared like any other directory.
  std::filesystem::permissions(staging_, std::filesystem::perms(0755));
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

bool OutputSet::owns(const std::string& name) const {
  for (const std::string& o : owned_) {
    if (o == name) return true;
  }
  return false;
}

void OutputSet::write(const std::filesystem::path& relative, std::string_view content) {
  if (relative.empty() || relative.is_absolute() || !owns(relative.begin()->string())) {
    throw std::logic_error("OutputSet: " + relative.string() + " is not one of the job's outputs");
  }
  const std::filesystem::path path = staging_ / relative;
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, content);
}

bool OutputSet::has_previous() const {
  std::error_code ec;
  for (const std::string& o : owned_) {
    if (std::filesystem::exists(std::filesystem::symlink_status(target_ / o, ec))) return true;
  }
  return false;
}

void OutputSet::commit() {
  namespace fs = std::filesystem;
  if (committed_) throw std::logic_error("OutputSet: committed twice");
  std::error_code ec;
  const fs::file_status st = fs::status(target_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw std::runtime_error(target_.string() + " exists and is not a directory");
    for (const fs::directory_entry& e : fs::directory_iterator(target_)) {
      const std::string name = e.path().filename().string();
      if (!owns(name)) carry(e.path(), staging_ / name);
    }
    // One atomic swap: readers see the previous set or the new one.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_, ec);  // now the previous set; a leftover is harmless
    } else if (errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP) {
      // A file system without the exchange: two renames, the previous set moved aside first and
      // moved back if the second fails (DIR is absent between them, never half-replaced).
      const fs::path previous = staging_.string() + ".previous";
      if (std::rename(target_.c_str(), previous.c_str()) != 0)
        fail(target_, "cannot move the previous outputs aside", errno);
      if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
        const int err = errno;
        (void)std::rename(previous.c_str(), target_.c_str());
        fail(target_, "cannot move the new outputs in", err);
      }
      committed_ = true;
      fs::remove_all(previous, ec);
    } else {
      fail(target_, "cannot swap in the new outputs (renameat2 RENAME_EXCHANGE)", errno);
    }
  } else {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) fail(target_, "cannot move the new outputs in", errno);
    committed_ = true;
  }
  sync_directory(target_.parent_path());
}

}  // namespace amtcal::calib
