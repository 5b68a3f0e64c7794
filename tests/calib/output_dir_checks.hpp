// For the tests of the jobs' output directories: a directory's files with their bytes (to see
// that a failed job left it byte-identical), and the staging directories an OutputSet left
// beside it (there must be none).
#ifndef AMTCAL_TESTS_CALIB_OUTPUT_DIR_CHECKS_HPP
#define AMTCAL_TESTS_CALIB_OUTPUT_DIR_CHECKS_HPP

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "text_file.hpp"

namespace amtcal::test {

/// Every regular file under dir, by relative path, with its content.
inline std::map<std::string, std::string> files_under(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = read_text(e.path());
  }
  return files;
}

/// Staging directories of an OutputSet for dir left in dir's parent, and temporary files of
/// write_file_atomically left anywhere under dir.
inline std::vector<std::string> leftovers(const std::filesystem::path& dir) {
  std::vector<std::string> left;
  const std::string prefix = calib::OutputSet::staging_prefix(dir);
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::absolute(dir).parent_path())) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) left.push_back(e.path().string());
  }
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) left.push_back(e.path().string());
  }
  return left;
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_CALIB_OUTPUT_DIR_CHECKS_HPP
