#include "amtcal/calib/formats/csv_text.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "amtcal/calib/formats/input_error.hpp"

namespace amtcal::calib {

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<CsvLine> csv_lines(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<CsvLine> out;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = (nl == std::string_view::npos) ? text.size() + 1 : nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.push_back({line, ++number});
  }
  return out;
}

namespace {

/// Length of the valid UTF-8 sequence at s[i], 0 if there is none.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(s[k]); };
  const std::uint8_t b = byte(i);
  if (b < 0x80) return 1;
  std::size_t n = 0;
  std::uint32_t cp = 0, min = 0;
  if ((b & 0xE0) == 0xC0) {
    n = 2, cp = b & 0x1F, min = 0x80;
  } else if ((b & 0xF0) == 0xE0) {
    n = 3, cp = b & 0x0F, min = 0x800;
  } else if ((b & 0xF8) == 0xF0) {
    n = 4, cp = b & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  const bool surrogate = cp >= 0xD800 && cp <= 0xDFFF;
  return cp < min || cp > 0x10FFFF || surrogate ? 0 : n;
}

}  // namespace

void require_utf8(std::string_view text, const std::string& name) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<std::uint8_t>(text[i])));
      throw InputError(name, line, column, "", std::string("not UTF-8 text (byte ") + hex + ")");
    }
    if (text[i] == '\n') {
      ++line, column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

std::vector<CsvField> split_csv_fields(std::string_view line) {
  std::vector<CsvField> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t len = (comma == std::string_view::npos) ? std::string_view::npos : comma - start;
    out.push_back({trim_blanks(line.substr(start, len)), static_cast<int>(start) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<MetadataComment> parse_metadata_comment(std::string_view trimmed_line) {
  const std::string_view body = trim_blanks(trimmed_line.substr(1));
  const std::size_t eq = body.find('=');
  if (eq == std::string_view::npos) return std::nullopt;
  return MetadataComment{std::string(trim_blanks(body.substr(0, eq))), std::string(trim_blanks(body.substr(eq + 1)))};
}

std::string csv_quoted_text(std::string_view text) {
  std::string s(text);
  std::replace(s.begin(), s.end(), '"', '\'');
  return "\"" + s + "\"";
}

}  // namespace amtcal::calib
