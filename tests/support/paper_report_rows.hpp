#pragma once
// Test support for `formflight paper`: reading table rows back from report.md.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace ff::test {

// The cells of the report.md table row whose first cell is `first` (empty when absent). Cells are
// separated by " | "; a '|' inside a cell is written "\|" and stays escaped here.
inline std::vector<std::string> report_row(const std::string& md, const std::string& first) {
  const std::string start = "| " + first + " |";
  const std::size_t at = md.find("\n" + start);
  if (at == std::string::npos) return {};
  const std::string line = md.substr(at + 1, md.find('\n', at + 1) - at - 1);
  std::vector<std::string> cells;
  std::size_t k = 1;
  while (k < line.size()) {
    const std::size_t end = line.find(" |", k + 1);
    if (end == std::string::npos) break;
    cells.push_back(line.substr(k + 1, end - k - 1));
    k = end + 2;
  }
  return cells;
}

// The "this tool" column (third) of a comparison row as a number; NaN when the row is absent.
inline double report_value(const std::string& md, const std::string& quantity) {
  const auto cells = report_row(md, quantity);
  return cells.size() >= 3 ? std::strtod(cells[2].c_str(), nullptr) : std::nan("");
}

}  // namespace ff::test
