// Strict reader for the TOML job and scenario files. Every value is read through a typed
// accessor with its allowed range; anything else is an InputError that names file, line,
// column and the dotted field, e.g.
//   tune.toml:12:14: ga.population: 0 is out of range (allowed 2 .. 100000)
// Unknown keys (typos) are errors too: finish() rejects every key nobody read.
// Rejected besides: duplicate keys, wrong types, NaN/inf, hexadecimal/octal/binary integers,
// and text that is not a number ("12ms", "1,5" are TOML syntax errors).
#ifndef AMTCAL_CALIB_CONFIG_HPP
#define AMTCAL_CALIB_CONFIG_HPP

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace amtcal::calib {

struct Range {
  double min;
  double max;
};

class ConfigTable {
 public:
  /// Required values.
  double number(std::string_view key, Range allowed);
  std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max);
  std::string string(std::string_view key, const std::vector<std::string>& allowed = {});
  bool boolean(std::string_view key);
  std::vector<double> numbers(std::string_view key, Range allowed, std::size_t min_count, std::size_t max_count);
  std::vector<std::int64_t> integers(std::string_view key, std::int64_t min, std::int64_t max, std::size_t min_count,
                                     std::size_t max_count);
  std::vector<std::string> strings(std::string_view key, const std::vector<std::string>& allowed, std::size_t min_count,
                                   std::size_t max_count);
  ConfigTable table(std::string_view key);
  std::vector<ConfigTable> tables(std::string_view key);  ///< an array of tables ([[key]])

  /// Optional values: the default when the key is absent, the same checks when present.
  double number_or(std::string_view key, double fallback, Range allowed);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max);
  std::string string_or(std::string_view key, std::string fallback, const std::vector<std::string>& allowed = {});
  bool boolean_or(std::string_view key, bool fallback);
  std::optional<ConfigTable> optional_table(std::string_view key);
  bool has(std::string_view key) const;

  /// Throws for the first key of this table that was not read (a typo, an unsupported
  /// option). Call it on every table once it is read, sub-tables included.
  void finish();
  /// Throws an InputError at `key`'s position (or the table's if absent): for consistency
  /// checks between values, e.g. a lower bound above the upper one.
  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;

  const std::string& path() const { return path_; }

 private:
  friend class ConfigFile;
  ConfigTable(std::shared_ptr<const std::string> file, const toml::table* table, std::string path);
  const toml::node* find(std::string_view key) const;
  const toml::node& require(std::string_view key) const;
  std::string field(std::string_view key) const;
  [[noreturn]] void fail_at(const toml::node& node, std::string_view key, const std::string& reason) const;
  double to_number(const toml::node& node, std::string_view key, Range allowed) const;
  std::string to_string(const toml::node& node, std::string_view key, const std::vector<std::string>& allowed) const;
  const toml::node& require_array(std::string_view key, std::size_t min_count, std::size_t max_count) const;
  std::int64_t to_integer(const toml::node& node, std::string_view key, std::int64_t min, std::int64_t max) const;

  std::shared_ptr<const std::string> file_;
  const toml::table* table_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

/// Owns the parsed document; tables handed out borrow it.
class ConfigFile {
 public:
  static ConfigFile load(const std::filesystem::path& path);
  static ConfigFile parse(std::string_view text, const std::string& name);
  ConfigFile(ConfigFile&&) noexcept;
  ConfigFile& operator=(ConfigFile&&) noexcept;
  ~ConfigFile();

  ConfigTable& root() { return *root_; }
  const std::string& name() const { return *name_; }

 private:
  ConfigFile(std::unique_ptr<toml::table> doc, std::shared_ptr<const std::string> name);
  std::unique_ptr<toml::table> doc_;
  std::shared_ptr<const std::string> name_;
  std::unique_ptr<ConfigTable> root_;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_CONFIG_HPP
