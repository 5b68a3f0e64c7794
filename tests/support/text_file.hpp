// The whole content of a file as the tests compare it (binary: no newline translation); empty
// when the file cannot be read (the comparison then fails and names the file).
#ifndef AMTCAL_TESTS_SUPPORT_TEXT_FILE_HPP
#define AMTCAL_TESTS_SUPPORT_TEXT_FILE_HPP

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace amtcal::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_SUPPORT_TEXT_FILE_HPP
