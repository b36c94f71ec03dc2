#include "sim/gravity/gravity_field.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

namespace ff {

namespace {

// Degrees above this are refused before any allocation: the largest published static models
// reach about 5540, and a corrupted max_degree must not turn into a multi-gigabyte allocation.
constexpr int kMaxSupportedDegree = 20000;

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

// Splits a line at blanks (space, tab), keeping 1-based columns. Reuses `out` to stay cheap on
// large files.
void split(std::string_view line, std::vector<Token>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           const auto lower = [](char ch) { return (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch; };
           return lower(x) == lower(y);
         });
}

// A decimal floating-point number with an optional sign and an E, e, D or d exponent; finite.
std::optional<double> parse_double(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  if (text.empty() || text.size() > 64) return std::nullopt;
  std::array<char, 64> buffer{};
  std::transform(text.begin(), text.end(), buffer.begin(), [](char ch) { return (ch == 'D' || ch == 'd') ? 'e' : ch; });
  // Only digits, sign, point and exponent: from_chars would also accept "inf" and "nan".
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = buffer[i];
    if (!((ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+' || ch == 'e' || ch == 'E'))
      return std::nullopt;
  }
  double value = 0.0;
  const char* end = buffer.data() + text.size();
  const auto [ptr, ec] = std::from_chars(buffer.data(), end, value, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  int value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

struct Line {
  std::string_view text;
  int number = 0;  // 1-based
};

class GfcParser {
 public:
  GfcParser(std::string path, std::string text, int degree)
      : path_(std::move(path)), text_(std::move(text)), degree_(degree) {
    split_lines();
  }

  GravityField parse() {
    const std::size_t data_start = parse_header();
    parse_data(data_start);
    return std::move(field_);
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw GfcError(path_, line, column, message);
  }
  [[noreturn]] void fail_at(const Line& line, const Token& token, const std::string& message) const {
    fail(line.number, token.column, message);
  }
  // The position just past the last character of the file.
  [[noreturn]] void fail_at_end(const std::string& message) const {
    if (lines_.empty()) fail(1, 1, message);
    const Line& last = lines_.back();
    fail(last.number, static_cast<int>(last.text.size()) + 1, message);
  }

  void split_lines() {
    std::string_view rest(text_);
    int number = 0;
    while (!rest.empty()) {
      const std::size_t end = rest.find('\n');
      std::string_view line = rest.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back({line, ++number});
      if (end == std::string_view::npos) {
        ends_with_newline_ = false;
        break;
      }
      rest.remove_prefix(end + 1);
    }
  }

  // Returns the index of the first line after end_of_head.
  std::size_t parse_header() {
    std::vector<Token> tokens;
    // Everything before begin_of_head is comment, but only if begin_of_head precedes end_of_head.
    std::size_t first = 0;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      split(lines_[i].text, tokens);
      if (tokens.empty()) continue;
      if (iequals(tokens[0].text, "end_of_head")) break;
      if (iequals(tokens[0].text, "begin_of_head")) {
        first = i + 1;
        break;
      }
    }
    for (std::size_t i = first; i < lines_.size(); ++i) {
      const Line& line = lines_[i];
      split(line.text, tokens);
      if (tokens.empty()) continue;
      if (iequals(tokens[0].text, "end_of_head")) {
        finish_header(line, tokens[0]);
        return i + 1;
      }
      header_line(line, tokens);
    }
    fail_at_end("missing end_of_head (file truncated in the header?)");
  }

  const Token& value_of(const Line& line, const std::vector<Token>& tokens) const {
    if (tokens.size() < 2)
      fail(line.number, static_cast<int>(line.text.size()) + 1,
           "missing value for '" + std::string(tokens[0].text) + "'");
    return tokens[1];
  }

  void header_line(const Line& line, const std::vector<Token>& tokens) {
    static constexpr std::array<std::string_view, 9> keys = {"product_type", "modelname",   "earth_gravity_constant",
                                                             "radius",       "max_degree",  "errors",
                                                             "norm",         "tide_system", "format"};
    const auto key =
        std::find_if(keys.begin(), keys.end(), [&](std::string_view k) { return iequals(k, tokens[0].text); });
    if (key == keys.end()) return;  // free text inside the header
    const std::size_t key_index = static_cast<std::size_t>(key - keys.begin());
    if (seen_key_[key_index])
      fail_at(line, tokens[0], "duplicate header keyword '" + std::string(tokens[0].text) + "'");
    seen_key_[key_index] = true;
    const std::string_view name = *key;
    if (name == "modelname") {  // the rest of the line, which may contain blanks
      if (tokens.size() > 1) {
        std::string_view rest = line.text.substr(static_cast<std::size_t>(tokens[1].column) - 1);
        while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
        field_.model_name = std::string(rest);
      }
      return;
    }
    const Token& value = value_of(line, tokens);
    if (name == "product_type") {
      if (!iequals(value.text, "gravity_field"))
        fail_at(line, value, "product_type '" + std::string(value.text) + "' is not gravity_field");
    } else if (name == "earth_gravity_constant" || name == "radius") {
      const auto number = parse_double(value.text);
      if (!number) fail_at(line, value, "malformed number '" + std::string(value.text) + "'");
      if (!(*number > 0.0)) fail_at(line, value, std::string(name) + " must be positive");
      (name == "radius" ? field_.radius_m : field_.gm_m3_s2) = *number;
    } else if (name == "max_degree") {
      const auto number = parse_int(value.text);
      if (!number) fail_at(line, value, "malformed integer '" + std::string(value.text) + "'");
      if (*number < 0 || *number > kMaxSupportedDegree)
        fail_at(line, value,
                "max_degree " + std::to_string(*number) + " out of range 0.." + std::to_string(kMaxSupportedDegree));
      field_.max_degree = *number;
      max_degree_line_ = line.number;
      max_degree_column_ = value.column;
    } else if (name == "errors") {
      if (iequals(value.text, "no")) sigma_columns_ = 0;
      else if (iequals(value.text, "formal") || iequals(value.text, "calibrated")) sigma_columns_ = 2;
      else if (iequals(value.text, "calibrated_and_formal")) sigma_columns_ = 4;
      else fail_at(line, value, "unknown errors value '" + std::string(value.text) + "'");
    } else if (name == "norm") {
      if (!iequals(value.text, "fully_normalized"))
        fail_at(line, value, "norm '" + std::string(value.text) + "' is not supported (only fully_normalized)");
    } else if (name == "tide_system") {
      if (iequals(value.text, "tide_free")) field_.tide_system = TideSystem::tide_free;
      else if (iequals(value.text, "zero_tide")) field_.tide_system = TideSystem::zero_tide;
      else if (iequals(value.text, "mean_tide")) field_.tide_system = TideSystem::mean_tide;
      else field_.tide_system = TideSystem::unknown;
    } else if (name == "format") {
      if (!iequals(value.text, "icgem1.0") && !iequals(value.text, "icgem2.0"))
        fail_at(line, value, "unsupported format '" + std::string(value.text) + "'");
    }
  }

  void finish_header(const Line& line, const Token& end_token) {
    const auto require = [&](std::size_t key_index, const char* key) {
      if (!seen_key_[key_index])
        fail_at(line, end_token, std::string("missing header keyword '") + key + "' before end_of_head");
    };
    require(2, "earth_gravity_constant");
    require(3, "radius");
    require(4, "max_degree");
    file_max_degree_ = field_.max_degree;
    if (degree_ > file_max_degree_)
      fail(max_degree_line_, max_degree_column_,
           "requested degree " + std::to_string(degree_) + " exceeds the field's max_degree " +
               std::to_string(file_max_degree_));
    // Before allocating for max_degree: a file too short to hold its rows is refused, so that a
    // small damaged file cannot demand gigabytes (degree 20000 needs 2e8 coefficients). The
    // shortest data line is "gfc n m C S" with one-digit fields: 11 characters.
    constexpr std::size_t kShortestDataLine = 11;
    const std::size_t rows = GravityField::size_for_degree(file_max_degree_) - GravityField::size_for_degree(1);
    if (file_max_degree_ >= 2 && rows > text_.size() / kShortestDataLine)
      fail(max_degree_line_, max_degree_column_,
           "max_degree " + std::to_string(file_max_degree_) + " needs " + std::to_string(rows) +
               " coefficient lines, more than this file of " + std::to_string(text_.size()) +
               " bytes can hold (truncated?)");
    kept_degree_ = degree_ >= 0 ? degree_ : file_max_degree_;
    field_.max_degree = kept_degree_;
    field_.c.assign(GravityField::size_for_degree(kept_degree_), 0.0);
    field_.s.assign(GravityField::size_for_degree(kept_degree_), 0.0);
    field_.c[0] = 1.0;  // the geocentric default of an omitted C00
    seen_.assign(GravityField::size_for_degree(file_max_degree_), 0);
  }

  void parse_data(std::size_t first) {
    std::vector<Token> tokens;
    static constexpr std::array<std::string_view, 5> time_variable = {"gfct", "trnd", "acos", "asin", "dot"};
    for (std::size_t i = first; i < lines_.size(); ++i) {
      const Line& line = lines_[i];
      split(line.text, tokens);
      if (tokens.empty()) continue;
      const Token& key = tokens[0];
      if (std::any_of(time_variable.begin(), time_variable.end(),
                      [&](std::string_view k) { return iequals(k, key.text); }))
        fail_at(line, key,
                "time-variable coefficients ('" + std::string(key.text) + "') are not supported: static fields only");
      if (!iequals(key.text, "gfc")) fail_at(line, key, "unknown data keyword '" + std::string(key.text) + "'");
      coefficient_line(line, tokens, i + 1 == lines_.size());
    }
    check_complete();
  }

  void coefficient_line(const Line& line, const std::vector<Token>& tokens, bool last_line) {
    const std::size_t expected = 5 + static_cast<std::size_t>(std::max(sigma_columns_, 0));
    if (tokens.size() < expected) {
      if (last_line && !ends_with_newline_) fail_at_end("file truncated inside a coefficient line");
      fail(line.number, static_cast<int>(line.text.size()) + 1,
           "expected " + std::to_string(expected) + " columns, found " + std::to_string(tokens.size()));
    }
    if (sigma_columns_ >= 0 && tokens.size() > expected)
      fail_at(line, tokens[expected],
              "unexpected column " + std::to_string(expected + 1) + " (errors declares " +
                  std::to_string(sigma_columns_) + " sigma columns)");
    const auto n = parse_int(tokens[1].text);
    if (!n) fail_at(line, tokens[1], "malformed degree '" + std::string(tokens[1].text) + "'");
    const auto m = parse_int(tokens[2].text);
    if (!m) fail_at(line, tokens[2], "malformed order '" + std::string(tokens[2].text) + "'");
    if (*n < 0 || *n > file_max_degree_)
      fail_at(
          line, tokens[1],
          "degree " + std::to_string(*n) + " out of range 0.." + std::to_string(file_max_degree_) + " (max_degree)");
    if (*m < 0) fail_at(line, tokens[2], "order " + std::to_string(*m) + " is negative");
    if (*m > *n) fail_at(line, tokens[2], "order " + std::to_string(*m) + " exceeds degree " + std::to_string(*n));
    std::array<double, 2> cs{};
    for (std::size_t k = 3; k < tokens.size(); ++k) {
      const auto value = parse_double(tokens[k].text);
      if (!value) fail_at(line, tokens[k], "malformed number '" + std::string(tokens[k].text) + "'");
      if (k < 5) cs[k - 3] = *value;
    }
    if (*m == 0 && cs[1] != 0.0) fail_at(line, tokens[4], "S of order 0 must be zero");
    const std::size_t index = GravityField::index(*n, *m);
    if (seen_[index])
      fail_at(line, tokens[1], "duplicate coefficient n=" + std::to_string(*n) + " m=" + std::to_string(*m));
    seen_[index] = 1;
    if (*n <= kept_degree_) {
      field_.c[index] = cs[0];
      field_.s[index] = cs[1];
    }
  }

  void check_complete() const {
    for (int n = 2; n <= file_max_degree_; ++n)
      for (int m = 0; m <= n; ++m)
        if (!seen_[GravityField::index(n, m)])
          fail_at_end("missing coefficient n=" + std::to_string(n) + " m=" + std::to_string(m) + " (max_degree " +
                      std::to_string(file_max_degree_) + " declared at line " + std::to_string(max_degree_line_) +
                      "; file truncated?)");
  }

  std::string path_;
  std::string text_;
  int degree_;
  std::vector<Line> lines_;
  bool ends_with_newline_ = true;
  GravityField field_;
  std::array<bool, 9> seen_key_{};
  int sigma_columns_ = -1;  // -1: no errors keyword, any number of trailing sigma columns
  int max_degree_line_ = 0, max_degree_column_ = 0;
  int kept_degree_ = -1;      // coefficients stored: n <= kept_degree_
  int file_max_degree_ = -1;  // coefficients validated: n <= file_max_degree_ (the declared max_degree)
  std::vector<char> seen_;
};

}  // namespace

GravityField zero_field(std::string model_name, double gm_m3_s2, double radius_m, int degree) {
  GravityField field;
  field.model_name = std::move(model_name);
  field.gm_m3_s2 = gm_m3_s2;
  field.radius_m = radius_m;
  field.max_degree = degree;
  field.c.assign(GravityField::size_for_degree(degree), 0.0);
  field.s.assign(GravityField::size_for_degree(degree), 0.0);
  return field;
}

GravityField read_gfc(const std::string& path, int degree) {
  if (degree < -1) throw std::invalid_argument("read_gfc: degree must be >= 0, or -1 for all of the file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GfcError(path, 0, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw GfcError(path, 0, 0, "read error");
  return GfcParser(path, std::move(text).str(), degree).parse();
}

}  // namespace ff
