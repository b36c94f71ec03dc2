#pragma once
// A user error located in a text file; what() is "FILE:LINE:COL: message" (LINE and COL
// 1-based), or "FILE: message" for a problem that belongs to no line (line() == 0).
//
// A reader that checks a whole file collects its errors in a SourceErrorList and throws them
// together: file(), line(), column() and message() are then the first error's, what() lists
// every error, one "FILE:LINE:COL: message" per line, and errors() holds each of them.
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ff {

// One located error, as a SourceError holds it.
struct LocatedError {
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;

  std::string text() const {
    return line <= 0 ? file + ": " + message
                     : file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
  }
};

class SourceError : public std::runtime_error {
 public:
  SourceError(std::string file, int line, int column, std::string message)
      : SourceError(std::vector<LocatedError>{{std::move(file), line, column, std::move(message)}}, 0) {}
  // Several errors (at least one), reported in the given order; `not_shown` more were found
  // but left out (what() ends with a line that says how many).
  SourceError(std::vector<LocatedError> errors, std::size_t not_shown)
      : std::runtime_error(joined(errors, not_shown)), errors_(std::move(errors)) {}

  const std::string& file() const { return errors_.front().file; }
  int line() const { return errors_.front().line; }
  int column() const { return errors_.front().column; }
  const std::string& message() const { return errors_.front().message; }
  const std::vector<LocatedError>& errors() const { return errors_; }
  LocatedError located() const { return errors_.front(); }

 private:
  static std::string joined(const std::vector<LocatedError>& errors, std::size_t not_shown) {
    std::string text;
    for (const LocatedError& e : errors) {
      if (!text.empty()) text.push_back('\n');
      text.append(e.text());
    }
    if (not_shown > 0) {
      text.push_back('\n');
      text.append(errors.front().file).append(": ").append(std::to_string(not_shown));
      text.append(not_shown == 1 ? " more error not shown" : " more errors not shown");
    }
    return text;
  }

  std::vector<LocatedError> errors_;
};

// The errors found while checking one file, reported in file order. A reader that checks the
// file out of order (by_position) has them sorted: errors in `file` by line, then column, and
// errors located in other files (a gravity field) after them in the order found. A reader that
// reads from top to bottom, includes in place, keeps them as found. At most kMaxReported are
// reported.
class SourceErrorList {
 public:
  static constexpr std::size_t kMaxReported = 20;
  enum class Order { by_position, as_found };

  explicit SourceErrorList(std::string file, Order order = Order::by_position)
      : file_(std::move(file)), order_(order) {}

  void add(const SourceError& e) {
    for (const LocatedError& x : e.errors()) errors_.push_back(x);
  }
  bool empty() const { return errors_.empty(); }
  std::size_t size() const { return errors_.size(); }

  // Throws E (a SourceError) with the errors in report order, if there are any.
  template <class E>
  void throw_if_any() const {
    if (errors_.empty()) return;
    std::vector<LocatedError> sorted = errors_;
    if (order_ == Order::by_position) sort_by_position(sorted);
    // The same error found twice (e.g. by two checks of one value) is reported once.
    sorted.erase(std::unique(sorted.begin(), sorted.end(),
                             [](const LocatedError& a, const LocatedError& b) { return a.text() == b.text(); }),
                 sorted.end());
    const std::size_t not_shown = sorted.size() > kMaxReported ? sorted.size() - kMaxReported : 0;
    sorted.resize(sorted.size() - not_shown);
    throw E(std::move(sorted), not_shown);
  }

 private:
  void sort_by_position(std::vector<LocatedError>& sorted) const {
    std::stable_sort(sorted.begin(), sorted.end(), [this](const LocatedError& a, const LocatedError& b) {
      const bool a_here = a.file == file_, b_here = b.file == file_;
      if (a_here != b_here) return a_here;
      if (!a_here) return false;
      return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
  }

  std::string file_;
  Order order_;
  std::vector<LocatedError> errors_;
};

}  // namespace ff
