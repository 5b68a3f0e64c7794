// The one error type for bad user input on the host side (traces, configs, maps): it names
// the file, line, column and field, so every message reads
//   file:line:column: field: reason
// Column 0 means "the whole line", line 0 "the whole file".
#ifndef AMTCAL_CALIB_INPUT_ERROR_HPP
#define AMTCAL_CALIB_INPUT_ERROR_HPP

#include <stdexcept>
#include <string>

namespace amtcal::calib {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string field, const std::string& reason)
      : std::runtime_error(format(file, line, column, field, reason)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        field_(std::move(field)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& file, int line, int column, const std::string& field,
                            const std::string& reason) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (line > 0 && column > 0) s += ":" + std::to_string(column);
    s += ": ";
    if (!field.empty()) s += field + ": ";
    return s + reason;
  }

  std::string file_;
  int line_;
  int column_;
  std::string field_;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_INPUT_ERROR_HPP
