#include "app/interchange/czml_numbers.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace ff::czml {

void append_shortest(std::string& out, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

// x with at most `decimals` digits after the point, trailing zeros dropped ("-3241.8783", "12.5",
// "0"): the shortest text of a value rounded to a decimal resolution, which the shortest
// round-trip form of the rounded double is not ("-3241.8783000000003").
void append_fixed(std::string& out, double x, int decimals) {
  char buffer[48];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, decimals);
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  if (text == "-0") text = "0";
  out.append(text);
}

// The text append_shortest gives a whole number of metres, without the general routine where that
// is certain: a nonzero integer whose last digit is not 0 has no shorter exponent form.
void append_metres(std::string& out, double x) {
  if (std::abs(x) < 1e15) {
    const auto n = static_cast<long long>(x);
    if (n != 0 && n % 10 != 0 && static_cast<double>(n) == x) {
      char buffer[24];
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, n);
      out.append(buffer, result.ptr);
      return;
    }
  }
  append_shortest(out, x);
}

// The text append_fixed(x, 4) gives, from the integer x * 1e4 where its rounding is certain: the
// product's own rounding (under 1e-7 of a unit for |x| < 1e8) cannot move it across a half.
void append_fixed4(std::string& out, double x) {
  const double scaled = x * 1e4;
  const double nearest = std::nearbyint(scaled);
  if (!(std::abs(x) < 1e8) || std::abs(std::abs(scaled - nearest) - 0.5) < 1e-3 || nearest == 0.0) {
    append_fixed(out, x, 4);
    return;
  }
  auto n = static_cast<long long>(nearest);
  if (n < 0) {
    out += '-';
    n = -n;
  }
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, n).ptr;
  std::string_view text(digits, static_cast<std::size_t>(end - digits));
  constexpr std::size_t kDecimals = 4;
  if (text.size() <= kDecimals) {
    out += "0.";
    out.append(kDecimals - text.size(), '0');
  } else {
    out.append(text.substr(0, text.size() - kDecimals));
    out += '.';
  }
  std::string_view fraction = text.substr(text.size() > kDecimals ? text.size() - kDecimals : 0);
  while (!fraction.empty() && fraction.back() == '0') fraction.remove_suffix(1);
  if (fraction.empty()) {
    out.pop_back();  // the point
  } else {
    out.append(fraction);
  }
}

}  // namespace ff::czml
