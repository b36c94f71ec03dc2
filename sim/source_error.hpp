#pragma once
// A user error located in a text file; what() is "FILE:LINE:COL: message" (LINE and COL
// 1-based), or "FILE: message" for a problem that belongs to no line (line() == 0).
#include <stdexcept>
#include <string>

namespace ff {

class SourceError : public std::runtime_error {
 public:
  SourceError(std::string file, int line, int column, std::string message)
      : std::runtime_error(line <= 0
                               ? file + ": " + message
                               : file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message),
        file_(std::move(file)),
        line_(line),
        column_(column),
        message_(std::move(message)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_, column_;
  std::string message_;
};

}  // namespace ff
