#include "amtcal/calib/cli/command_line.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <variant>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/jobs/stop_request.hpp"

namespace amtcal::calib::cli {
namespace {

namespace fs = std::filesystem;

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string signal_name(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(sig);
}

/// The number in text, or the reason it is not a finite one.
std::variant<double, std::string> finite_value(const std::string& text) { return parse_finite_double(text); }

/// "" if dir is a directory this process may create files in, else why not (naming dir).
std::string writable_directory_problem(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return "directory " + dir.string() + " does not exist";
  if (!fs::is_directory(st)) return dir.string() + " is not a directory";
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return "cannot write in " + dir.string() + ": " + std::strerror(errno);
  return "";
}

bool digits(const std::string& s, std::size_t pos, std::size_t n, int& value) {
  if (pos + n > s.size()) return false;
  value = 0;
  for (std::size_t i = pos; i < pos + n; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    value = value * 10 + (s[i] - '0');
  }
  return true;
}

int days_in_month(int year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : kDays[month - 1];
}

}  // namespace

int run_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string program = argc > 0 ? fs::path(argv[0]).filename().string() : app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::ParseError& e) {
    std::string where = program;
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    fmt::print(stderr, "{}: {} (--help for usage)\n", where, one_line(e.what()));
    return kExitBadInput;
  }
  try {
    return body();
  } catch (const jobs::Interrupted& e) {
    fmt::print(stderr, "{}: interrupted by {}: {}\n", program, signal_name(e.signal_number()), one_line(e.what()));
    return signal_exit_code(e.signal_number());
  } catch (const InputError& e) {
    fmt::print(stderr, "{}: {}\n", program, one_line(e.what()));
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {  // a setting the algorithms reject
    fmt::print(stderr, "{}: {}\n", program, one_line(e.what()));
    return kExitBadInput;
  } catch (const std::exception& e) {  // the run failed: a write, the solver, memory
    fmt::print(stderr, "{}: error: {}\n", program, one_line(e.what()));
    return kExitRunFailed;
  } catch (...) {
    fmt::print(stderr, "{}: error: unknown exception\n", program);
    return kExitRunFailed;
  }
}

CLI::Validator finite() {
  return CLI::Validator(
      [](std::string& text) {
        const auto v = finite_value(text);
        const auto* why = std::get_if<std::string>(&v);
        return why != nullptr ? *why : std::string();
      },
      "FINITE", "finite");
}

CLI::Validator finite_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) {
        const auto v = finite_value(text);
        if (const auto* why = std::get_if<std::string>(&v)) return *why;
        const double x = std::get<double>(v);
        if (x < lo || x > hi) return fmt::format("{} is out of range (allowed {:g} .. {:g})", text, lo, hi);
        return std::string();
      },
      fmt::format("FINITE in [{:g} - {:g}]", lo, hi), "finite_range");
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) {
        const auto v = finite_value(text);
        if (const auto* why = std::get_if<std::string>(&v)) return *why;
        if (!(std::get<double>(v) > 0.0)) return text + " must be positive";
        return std::string();
      },
      "POSITIVE", "positive");
}

CLI::Validator non_negative_integer(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) {
        const bool all_digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!all_digits) return "'" + text + "' is not a non-negative integer";
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || value > max) {
          return fmt::format("{} is out of range (allowed 0 .. {})", text, max);
        }
        return std::string();
      },
      fmt::format("UINT in [0 - {}]", max), "non_negative_integer");
}

bool is_iso8601(const std::string& s) {
  int year = 0, month = 0, day = 0;
  if (!digits(s, 0, 4, year) || s.size() < 10 || s[4] != '-' || !digits(s, 5, 2, month) || s[7] != '-' ||
      !digits(s, 8, 2, day)) {
    return false;
  }
  if (month < 1 || month > 12 || day < 1 || day > days_in_month(year, month)) return false;
  if (s.size() == 10) return true;
  int hour = 0, minute = 0, second = 0;
  if (s[10] != 'T' || !digits(s, 11, 2, hour) || s.size() < 16 || s[13] != ':' || !digits(s, 14, 2, minute)) {
    return false;
  }
  if (hour > 23 || minute > 59) return false;
  std::size_t pos = 16;
  if (pos < s.size() && s[pos] == ':') {
    if (!digits(s, pos + 1, 2, second) || second > 60) return false;  // 60: a leap second
    pos += 3;
    if (pos < s.size() && s[pos] == '.') {
      const std::size_t first = ++pos;
      while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
      if (pos == first) return false;
    }
  }
  if (pos == s.size()) return true;
  if (s[pos] == 'Z') return pos + 1 == s.size();
  if (s[pos] != '+' && s[pos] != '-') return false;
  int offset_h = 0, offset_min = 0;
  return s.size() == pos + 6 && digits(s, pos + 1, 2, offset_h) && s[pos + 3] == ':' &&
         digits(s, pos + 4, 2, offset_min) && offset_h <= 23 && offset_min <= 59;
}

CLI::Validator iso8601() {
  return CLI::Validator(
      [](std::string& text) {
        if (is_iso8601(text)) return std::string();
        return "'" + one_line(text) + "' is not an ISO 8601 date or date-time (YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ)";
      },
      "ISO8601", "iso8601");
}

CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& text) {
        const std::string why = input_file_problem(text);
        return why.empty() ? why : text + ": " + why;
      },
      "FILE", "input_file");
}

CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& text) {
        if (text.empty()) return std::string("empty path");
        const fs::path p(text);
        std::error_code ec;
        if (fs::is_directory(p, ec)) return text + ": is a directory";
        const std::string why = writable_directory_problem(p.has_parent_path() ? p.parent_path() : fs::path("."));
        return why.empty() ? why : text + ": " + why;
      },
      "FILE", "output_file");
}

CLI::Validator output_directory() {
  return CLI::Validator(
      [](std::string& text) {
        if (text.empty()) return std::string("empty path");
        fs::path p(text);
        std::error_code ec;
        if (fs::exists(p, ec) && !fs::is_directory(p, ec)) return text + ": exists and is not a directory";
        // The nearest existing ancestor is where the job creates the missing directories.
        while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
        if (!fs::exists(p, ec)) p = ".";
        const std::string why = writable_directory_problem(p);
        return why.empty() ? why : text + ": " + why;
      },
      "DIR", "output_directory");
}

}  // namespace amtcal::calib::cli
