// The one low-level CSV text reader of the host side (traces, maps): lines with their
// numbers, fields with their columns. Policy, documented in docs/TRACE_FORMAT.md and
// docs/MAP_FORMAT.md: a UTF-8 byte-order mark at the start is skipped, LF and CRLF line
// ends are accepted, fields are split at every comma (no quoting) and trimmed of blanks.
#ifndef AMTCAL_CALIB_CSV_TEXT_HPP
#define AMTCAL_CALIB_CSV_TEXT_HPP

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace amtcal::calib {

struct CsvLine {
  std::string_view text;  ///< without the line end
  int number;             ///< 1-based
};

struct CsvField {
  std::string_view text;  ///< trimmed
  int column;             ///< 1-based character column where the raw field starts
};

/// All lines of text (empty ones included, so numbers stay right).
std::vector<CsvLine> csv_lines(std::string_view text);

/// Throws InputError (name:line:column) at the first byte of text that is not part of a valid
/// UTF-8 sequence (overlong forms, surrogates and code points above U+10FFFF included): the
/// files are UTF-8 text like the TOML configs, and their names and comments are copied into
/// the outputs.
void require_utf8(std::string_view text, const std::string& name);

std::vector<CsvField> split_csv_fields(std::string_view line);

std::string_view trim_blanks(std::string_view s);

/// A free-text field for the CSV files the jobs write (failure causes): in double quotes, with
/// any double quote inside turned into a single one, so a cause with commas stays one field.
std::string csv_quoted_text(std::string_view text);

/// A metadata comment `# key=value` of the map and calibration files, key and value trimmed.
struct MetadataComment {
  std::string key, value;
};
/// `trimmed_line` starts with '#'; nullopt for a free comment (no '=').
std::optional<MetadataComment> parse_metadata_comment(std::string_view trimmed_line);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_CSV_TEXT_HPP
