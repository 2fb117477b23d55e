#include "lgp/core/error.hpp"

namespace lgp {

std::string InputError::format(const std::string& file, int line, int column,
                               const std::string& field, const std::string& message) {
  std::string s;
  if (!file.empty()) {
    s.append(file);
    if (line > 0) {
      s.append(":").append(std::to_string(line));
      if (column > 0) s.append(":").append(std::to_string(column));
    }
    s.append(": ");
  }
  if (!field.empty()) s.append("'").append(field).append("': ");
  s.append(message);
  return s;
}

InputError::InputError(std::string file, int line, int column, std::string field,
                       std::string message)
    : std::runtime_error(format(file, line, column, field, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      message_(std::move(message)) {}

InputError::InputError(std::string field, std::string message)
    : InputError("", 0, 0, std::move(field), std::move(message)) {}

}  // namespace lgp
