// The one way every host-side reader (traces, configs, maps, calibrations, checkpoints, LCM logs)
// opens an input file, so a bad path reads the same everywhere:
//   path: is a directory
//   path: cannot read: No such file or directory      (the system's reason)
// The command-line validator for input files (calib/cli/command_line.hpp) asks the same question.
#ifndef AMTCAL_CALIB_INPUT_FILE_HPP
#define AMTCAL_CALIB_INPUT_FILE_HPP

#include <filesystem>
#include <string>

namespace amtcal::calib {

/// The whole content of the file; InputError (file = path, line 0) with one of the reasons above.
std::string read_input_file(const std::filesystem::path& path);

/// Why path cannot be read as an input file ("is a directory", "cannot read: ..."), "" if it can.
/// Opens the file (and closes it) without reading it.
std::string input_file_problem(const std::filesystem::path& path);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_INPUT_FILE_HPP
