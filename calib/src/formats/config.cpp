#include "amtcal/calib/formats/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"

namespace amtcal::calib {
namespace {

std::string describe(Range r) { return "allowed " + format_double_exact(r.min) + " .. " + format_double_exact(r.max); }

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
int column_of(const toml::node& n) { return static_cast<int>(n.source().begin.column); }

}  // namespace

ConfigTable::ConfigTable(std::shared_ptr<const std::string> file, const toml::table* table, std::string path)
    : file_(std::move(file)), table_(table), path_(std::move(path)) {}

std::string ConfigTable::field(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void ConfigTable::fail_at(const toml::node& node, std::string_view key, const std::string& reason) const {
  throw InputError(*file_, line_of(node), column_of(node), field(key), reason);
}

void ConfigTable::fail(std::string_view key, const std::string& reason) const {
  if (const toml::node* n = find(key)) fail_at(*n, key, reason);
  throw InputError(*file_, line_of(*table_), 0, field(key), reason);
}

const toml::node* ConfigTable::find(std::string_view key) const { return table_->get(key); }

bool ConfigTable::has(std::string_view key) const { return find(key) != nullptr; }

const toml::node& ConfigTable::require(std::string_view key) const {
  const toml::node* n = find(key);
  if (n == nullptr) {
    throw InputError(*file_, path_.empty() ? 0 : line_of(*table_), 0, field(key), "required key missing");
  }
  return *n;
}

double ConfigTable::to_number(const toml::node& n, std::string_view key, Range allowed) const {
  double v = 0.0;
  if (const auto* i = n.as_integer()) {
    if (i->flags() != toml::value_flags::none)
      fail_at(n, key, "only decimal numbers are accepted (" + describe(allowed) + ")");
    v = static_cast<double>(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    v = f->get();
    if (!std::isfinite(v)) fail_at(n, key, "must be a finite number, not nan or inf (" + describe(allowed) + ")");
  } else {
    fail_at(n, key, std::string("expected a number, found ") + type_name(n) + " (" + describe(allowed) + ")");
  }
  if (v < allowed.min || v > allowed.max) {
    fail_at(n, key, format_double_exact(v) + " is out of range (" + describe(allowed) + ")");
  }
  return v;
}

std::int64_t ConfigTable::to_integer(const toml::node& n, std::string_view key, std::int64_t min,
                                     std::int64_t max) const {
  const std::string range = "allowed " + std::to_string(min) + " .. " + std::to_string(max);
  const auto* i = n.as_integer();
  if (i == nullptr) fail_at(n, key, std::string("expected an integer, found ") + type_name(n) + " (" + range + ")");
  if (i->flags() != toml::value_flags::none) fail_at(n, key, "only decimal integers are accepted (" + range + ")");
  const std::int64_t v = i->get();
  if (v < min || v > max) fail_at(n, key, std::to_string(v) + " is out of range (" + range + ")");
  return v;
}

double ConfigTable::number(std::string_view key, Range allowed) {
  used_.emplace(key);
  return to_number(require(key), key, allowed);
}

double ConfigTable::number_or(std::string_view key, double fallback, Range allowed) {
  used_.emplace(key);  // known even when absent, so finish() can list it
  return has(key) ? number(key, allowed) : fallback;
}

std::int64_t ConfigTable::integer(std::string_view key, std::int64_t min, std::int64_t max) {
  used_.emplace(key);
  return to_integer(require(key), key, min, max);
}

std::int64_t ConfigTable::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max) {
  used_.emplace(key);
  return has(key) ? integer(key, min, max) : fallback;
}

std::string ConfigTable::to_string(const toml::node& n, std::string_view key,
                                   const std::vector<std::string>& allowed) const {
  const auto* s = n.as_string();
  if (s == nullptr) fail_at(n, key, std::string("expected a string, found ") + type_name(n));
  const std::string v = s->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail_at(n, key, "'" + v + "' is not one of: " + list);
  }
  return v;
}

std::string ConfigTable::string(std::string_view key, const std::vector<std::string>& allowed) {
  used_.emplace(key);
  return to_string(require(key), key, allowed);
}

std::string ConfigTable::string_or(std::string_view key, std::string fallback,
                                   const std::vector<std::string>& allowed) {
  used_.emplace(key);
  return has(key) ? string(key, allowed) : std::move(fallback);
}

bool ConfigTable::boolean(std::string_view key) {
  used_.emplace(key);
  const toml::node& n = require(key);
  const auto* b = n.as_boolean();
  if (b == nullptr) fail_at(n, key, std::string("expected true or false, found ") + type_name(n));
  return b->get();
}

bool ConfigTable::boolean_or(std::string_view key, bool fallback) {
  used_.emplace(key);
  return has(key) ? boolean(key) : fallback;
}

const toml::node& ConfigTable::require_array(std::string_view key, std::size_t min_count, std::size_t max_count) const {
  const toml::node& n = require(key);
  const auto* a = n.as_array();
  if (a == nullptr) fail_at(n, key, std::string("expected an array, found ") + type_name(n));
  if (a->size() < min_count || a->size() > max_count) {
    fail_at(n, key,
            "has " + std::to_string(a->size()) + " elements (allowed " + std::to_string(min_count) + " .. " +
                std::to_string(max_count) + ")");
  }
  return n;
}

std::vector<double> ConfigTable::numbers(std::string_view key, Range allowed, std::size_t min_count,
                                         std::size_t max_count) {
  used_.emplace(key);
  const toml::array& a = *require_array(key, min_count, max_count).as_array();
  std::vector<double> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back(to_number(*a.get(i), std::string(key) + "[" + std::to_string(i) + "]", allowed));
  }
  return out;
}

std::vector<std::int64_t> ConfigTable::integers(std::string_view key, std::int64_t min, std::int64_t max,
                                                std::size_t min_count, std::size_t max_count) {
  used_.emplace(key);
  const toml::array& a = *require_array(key, min_count, max_count).as_array();
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back(to_integer(*a.get(i), std::string(key) + "[" + std::to_string(i) + "]", min, max));
  }
  return out;
}

std::vector<std::string> ConfigTable::strings(std::string_view key, const std::vector<std::string>& allowed,
                                              std::size_t min_count, std::size_t max_count) {
  used_.emplace(key);
  const toml::array& a = *require_array(key, min_count, max_count).as_array();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back(to_string(*a.get(i), std::string(key) + "[" + std::to_string(i) + "]", allowed));
  }
  return out;
}

ConfigTable ConfigTable::table(std::string_view key) {
  used_.emplace(key);
  const toml::node& n = require(key);
  const auto* t = n.as_table();
  if (t == nullptr) fail_at(n, key, std::string("expected a table, found ") + type_name(n));
  return ConfigTable(file_, t, field(key));
}

std::optional<ConfigTable> ConfigTable::optional_table(std::string_view key) {
  used_.emplace(key);
  if (!has(key)) return std::nullopt;
  return table(key);
}

std::vector<ConfigTable> ConfigTable::tables(std::string_view key) {
  used_.emplace(key);
  const toml::node& n = require(key);
  const auto* a = n.as_array();
  if (a == nullptr || !a->is_array_of_tables()) {
    fail_at(n, key, std::string("expected an array of tables ([[") + field(key) + "]]), found " + type_name(n));
  }
  std::vector<ConfigTable> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.push_back(ConfigTable(file_, a->get(i)->as_table(), field(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void ConfigTable::finish() {
  for (const auto& [k, node] : *table_) {
    if (used_.count(k.str()) == 0) {
      std::string known;
      for (const std::string& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw InputError(*file_, static_cast<int>(k.source().begin.line), static_cast<int>(k.source().begin.column),
                       field(k.str()),
                       "unknown key" + (known.empty() ? std::string() : " (known keys: " + known + ")"));
    }
  }
}

ConfigFile::ConfigFile(std::unique_ptr<toml::table> doc, std::shared_ptr<const std::string> name)
    : doc_(std::move(doc)), name_(std::move(name)), root_(new ConfigTable(name_, doc_.get(), "")) {}
ConfigFile::ConfigFile(ConfigFile&&) noexcept = default;
ConfigFile& ConfigFile::operator=(ConfigFile&&) noexcept = default;
ConfigFile::~ConfigFile() = default;

ConfigFile ConfigFile::parse(std::string_view text, const std::string& name) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(name, 0, 0, "", "empty file");
  }
  try {
    auto doc = std::make_unique<toml::table>(toml::parse(text, name));
    return ConfigFile(std::move(doc), std::make_shared<const std::string>(name));
  } catch (const toml::parse_error& e) {
    throw InputError(name, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column), "",
                     std::string(e.description()));
  }
}

ConfigFile ConfigFile::load(const std::filesystem::path& path) { return parse(read_input_file(path), path.string()); }

}  // namespace amtcal::calib
