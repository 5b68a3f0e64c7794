// The command line of every amtcal executable (README "Exit codes"): one main wrapper that
// gives every program the same exit codes, and the option validators they share.
//   0            success
//   1            the run finished but its result is a failure (a shift did not complete, ...)
//   2            bad input: a usage error (unknown option, missing or malformed value) or a bad
//                file, with one line on stderr naming the option or file:line:column: field
//   128 + n      stopped by signal n (130 SIGINT, 143 SIGTERM)
// --help (and --version where there is one) exits 0.
#ifndef AMTCAL_CALIB_CLI_COMMAND_LINE_HPP
#define AMTCAL_CALIB_CLI_COMMAND_LINE_HPP

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>

namespace amtcal::calib::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

/// The exit status of a run stopped by signal_number (the shell's 128 + n convention).
constexpr int signal_exit_code(int signal_number) { return 128 + signal_number; }

/// Parses the command line and runs body. Usage errors and --help are handled here: a usage
/// error prints "program: reason (--help for usage)" and returns 2, --help/--version print and
/// return 0. Exceptions out of body become one line on stderr: jobs::Interrupted 128 + n,
/// InputError and any other std::exception 2 (the input could not be processed).
int run_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

/// A finite number (no nan, inf, trailing characters), parsed as every file reader does.
CLI::Validator finite();
/// A finite number in [lo, hi].
CLI::Validator finite_range(double lo, double hi);
/// A finite number > 0.
CLI::Validator positive();
/// Decimal digits only (no sign), at most max.
CLI::Validator non_negative_integer(std::uint64_t max);
/// An ISO 8601 calendar date or date-time: YYYY-MM-DD, optionally THH:MM[:SS[.fff]] and Z or
/// +HH:MM / -HH:MM, with valid month, day, hour, minute and second values.
CLI::Validator iso8601();
/// An existing file that can be opened for reading (not a directory): the input-file rule
/// (calib/formats/input_file.hpp).
CLI::Validator input_file();
/// A file to write: not a directory, in an existing, writable directory.
CLI::Validator output_file();
/// A directory to write into (created if missing): an existing writable directory, or a path
/// whose nearest existing ancestor is a writable directory.
CLI::Validator output_directory();

/// The text check behind iso8601() (for tests and non-CLI callers).
bool is_iso8601(const std::string& text);

}  // namespace amtcal::calib::cli

#endif  // AMTCAL_CALIB_CLI_COMMAND_LINE_HPP
