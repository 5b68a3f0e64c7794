// The one scratch directory of the tests: a fresh, uniquely named directory under the system
// temp directory (amtcal_<label>_XXXXXX, made by mkdtemp, so parallel ctest runs and repeated
// runs never share one), removed with everything in it when the object goes out of scope.
// Set AMTCAL_KEEP_TEST_DIRS=1 to keep the directories for debugging (each kept path is printed).
#ifndef AMTCAL_TESTS_SUPPORT_SCRATCH_DIR_HPP
#define AMTCAL_TESTS_SUPPORT_SCRATCH_DIR_HPP

#include <stdlib.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace amtcal::test {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& label) {
    const std::string pattern = (std::filesystem::temp_directory_path() / ("amtcal_" + label + "_XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) {
      throw std::runtime_error("ScratchDir: cannot create " + pattern + ": " + std::strerror(errno));
    }
    path_ = name.data();
  }
  ~ScratchDir() {
    if (keep()) {
      std::fprintf(stderr, "AMTCAL_KEEP_TEST_DIRS: kept %s\n", path_.c_str());
      return;
    }
    std::error_code ignored;  // a destructor does not throw; a leftover is no test failure
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ScratchDir(ScratchDir&&) = delete;
  ScratchDir& operator=(ScratchDir&&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }
  /// A subdirectory, created (with its parents) if missing.
  std::filesystem::path subdir(const std::filesystem::path& name) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p);
    return p;
  }

 private:
  static bool keep() {
    const char* v = std::getenv("AMTCAL_KEEP_TEST_DIRS");
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
  }
  std::filesystem::path path_;
};

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_SUPPORT_SCRATCH_DIR_HPP
