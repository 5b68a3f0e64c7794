// Atomic output, for one file and for a job's set of files.
//
// write_file_atomically: content goes to a temporary file in the target's directory, is
// flushed, and replaces the target by rename(2). A reader sees the old file or the new one,
// never half a file; a failure leaves the old file untouched.
//
// OutputSet: a job's outputs replaced together or not at all. They are written into a staging
// directory beside the output directory (`.<name>.tmp-XXXXXX`); commit() carries every entry of
// the existing output directory that the job does not own (resume state, files of other tools)
// into the staging directory as hard links, then swaps the two with one renameat2
// RENAME_EXCHANGE and removes the previous set (on a file system without the exchange: the
// previous directory renamed aside, the new one renamed in, the previous one moved back if that
// fails). Until the swap the output directory is as it was; an OutputSet destroyed without
// commit() removes its staging directory.
#ifndef AMTCAL_CALIB_ATOMIC_FILE_HPP
#define AMTCAL_CALIB_ATOMIC_FILE_HPP

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace amtcal::calib {

/// Throws std::runtime_error naming the path and the system error on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

class OutputSet {
 public:
  /// owned: the top-level names (files or directories) the job writes; an existing output
  /// directory's entries of these names are replaced by the new set (absent from it: removed).
  /// Creates the staging directory (and the output directory's parent).
  OutputSet(const std::filesystem::path& out_dir, std::vector<std::string> owned);
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  /// Writes relative (its first component one of the owned names) into the staging directory.
  void write(const std::filesystem::path& relative, std::string_view content);
  /// True if the output directory holds any owned entry: a previous set a failed run must keep.
  bool has_previous() const;
  /// Swaps the staged set in (see above). Throws std::runtime_error naming the directory.
  void commit();

  const std::filesystem::path& out_dir() const { return target_; }
  /// The staging directory's name prefix beside out_dir (for checks that none is left).
  static std::string staging_prefix(const std::filesystem::path& out_dir);

 private:
  bool owns(const std::string& name) const;
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::string> owned_;
  bool committed_ = false;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_ATOMIC_FILE_HPP
