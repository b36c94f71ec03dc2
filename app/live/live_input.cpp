#include "app/live/live_input.hpp"

#include <cmath>
#include <string>

#include "app/replay/replay_parameters.hpp"
#include "app/replay/replay_parser.hpp"

namespace ff {

namespace {

using render::InputEvent;

[[noreturn]] void fail(const std::string& message) { throw InputDecodeError(message); }

// Well-formed UTF-8 (no overlongs, no surrogates, <= U+10FFFF) without control characters.
bool is_clean_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f) return false;
      ++i;
      continue;
    }
    std::size_t n = 0;
    unsigned cp = 0;
    if ((c & 0xe0) == 0xc0) n = 1, cp = c & 0x1fu;
    else if ((c & 0xf0) == 0xe0) n = 2, cp = c & 0x0fu;
    else if ((c & 0xf8) == 0xf0) n = 3, cp = c & 0x07u;
    else return false;
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3fu);
    }
    const unsigned min_cp = n == 1 ? 0x80u : n == 2 ? 0x800u : 0x10000u;
    if (cp < min_cp || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) || (cp >= 0x80 && cp < 0xa0)) return false;
    i += n + 1;
  }
  return true;
}

void check_range(double value, double limit, const char* what) {
  if (std::fabs(value) > limit)
    fail(std::string(what) + " " + shortest_number(value) + " is out of range (|value| <= " + shortest_number(limit) +
         ")");
}

}  // namespace

InputEvent decode_input_line(std::string_view line) {
  if (line.size() > kMaxInputLineBytes) fail("line longer than " + std::to_string(kMaxInputLineBytes) + " bytes");
  InputEvent e;
  try {
    e = parse_input_statement(line, "input", 1);
  } catch (const ReplayError& error) {
    fail("column " + std::to_string(error.column()) + ": " + error.message());
  }
  // The channel's limits, beyond the syntax: what a person's pointer, wheel and typing give.
  switch (e.kind) {
    case InputEvent::Kind::mouse_move:
      check_range(e.x, kMaxPointerPx, "x");
      check_range(e.y, kMaxPointerPx, "y");
      break;
    case InputEvent::Kind::mouse_wheel:
      check_range(e.x, kMaxWheelNotches, "wheel");
      check_range(e.y, kMaxWheelNotches, "wheel");
      break;
    case InputEvent::Kind::text:
      if (e.text.empty() || e.text.size() > kMaxInputTextBytes)
        fail("text must have 1 to " + std::to_string(kMaxInputTextBytes) + " bytes");
      if (!is_clean_utf8(e.text)) fail("text must be UTF-8 without control characters");
      break;
    default: break;
  }
  return e;
}

std::vector<InputEvent> decode_input_body(std::string_view body) {
  if (body.size() > kMaxInputBodyBytes) fail("body larger than " + std::to_string(kMaxInputBodyBytes) + " bytes");
  std::vector<InputEvent> events;
  std::size_t line_number = 0;
  while (!body.empty()) {
    ++line_number;
    const std::size_t end = body.find('\n');
    std::string_view line = body.substr(0, end);
    body = end == std::string_view::npos ? std::string_view() : body.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (events.size() == kMaxInputEvents) fail("more than " + std::to_string(kMaxInputEvents) + " events");
    try {
      events.push_back(decode_input_line(line));
    } catch (const InputDecodeError& e) {
      fail("line " + std::to_string(line_number) + ": " + e.what());
    }
  }
  return events;
}

}  // namespace ff
