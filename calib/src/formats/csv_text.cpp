#include "amtcal/calib/formats/csv_text.hpp"

#include <algorithm>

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
