// Atomic file output: content goes to a temporary file in the target's directory, is
// flushed, and replaces the target by rename(2). A reader sees the old file or the new one,
// never half a file; a failure leaves the old file untouched.
#ifndef AMTCAL_CALIB_ATOMIC_FILE_HPP
#define AMTCAL_CALIB_ATOMIC_FILE_HPP

#include <filesystem>
#include <string_view>

namespace amtcal::calib {

/// Throws std::runtime_error naming the path and the system error on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_ATOMIC_FILE_HPP
