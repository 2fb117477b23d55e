#pragma once
// Errors at the boundary: bad input files, flags or numbers. Programmer errors are asserts;
// solver outcomes (infeasible, not converged) are reports, not errors.

#include <stdexcept>
#include <string>

namespace lgp {

/// Bad input. Carries where it came from so the user can fix it: the file, the 1-based line
/// and column (0 when unknown), and the field path inside the document (e.g. "objects[3].size").
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string field, std::string message);
  /// For input without a position (command-line flags): only the field and the message.
  InputError(std::string field, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, int line, int column, const std::string& field,
                            const std::string& message);
  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string field_;
  std::string message_;
};

}  // namespace lgp
