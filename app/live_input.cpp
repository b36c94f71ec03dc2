#include "app/live_input.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include "app/number_format.hpp"

namespace ff {

namespace {

using render::InputEvent;
using render::MouseButton;
using render::OverlayKey;

constexpr std::array<std::pair<OverlayKey, std::string_view>, 26> kKeyNames{{
    {OverlayKey::tab, "tab"},         {OverlayKey::left, "left"},           {OverlayKey::right, "right"},
    {OverlayKey::up, "up"},           {OverlayKey::down, "down"},           {OverlayKey::page_up, "page_up"},
    {OverlayKey::page_down, "page_down"}, {OverlayKey::home, "home"},       {OverlayKey::end, "end"},
    {OverlayKey::insert, "insert"},   {OverlayKey::del, "delete"},          {OverlayKey::backspace, "backspace"},
    {OverlayKey::space, "space"},     {OverlayKey::enter, "enter"},         {OverlayKey::escape, "escape"},
    {OverlayKey::keypad_enter, "keypad_enter"}, {OverlayKey::a, "a"},       {OverlayKey::c, "c"},
    {OverlayKey::v, "v"},             {OverlayKey::x, "x"},                 {OverlayKey::y, "y"},
    {OverlayKey::z, "z"},             {OverlayKey::ctrl, "ctrl"},           {OverlayKey::shift, "shift"},
    {OverlayKey::alt, "alt"},         {OverlayKey::super, "super"},
}};

[[noreturn]] void fail(const std::string& message) { throw InputDecodeError(message); }

// Splits at runs of spaces; a quoted word (text "...") stays one word, quotes included.
std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ') {
      ++i;
      continue;
    }
    std::size_t end = i;
    if (line[i] == '"') {
      end = line.find('"', i + 1);
      if (end == std::string_view::npos) fail("unterminated string");
      ++end;
      if (end < line.size() && line[end] != ' ') fail("a space must follow a string");
    } else {
      while (end < line.size() && line[end] != ' ') ++end;
    }
    words.push_back(line.substr(i, end - i));
    i = end;
  }
  return words;
}

double number_of(std::string_view word, double limit, const char* what) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
    fail(std::string("bad ") + what + " '" + std::string(word) + "' (a finite decimal number)");
  if (std::fabs(value) > limit) fail(std::string(what) + " " + std::string(word) + " is out of range (|value| <= " + format_number(limit) + ")");
  return value;
}

MouseButton button_of(std::string_view word) {
  if (word == "left") return MouseButton::left;
  if (word == "right") return MouseButton::right;
  if (word == "middle") return MouseButton::middle;
  fail("unknown mouse button '" + std::string(word) + "' (left, right, middle)");
}

bool transition_of(std::string_view word) {
  if (word == "press") return true;
  if (word == "release") return false;
  fail("expected press or release, got '" + std::string(word) + "'");
}

// Well-formed UTF-8 (no overlongs, no surrogates, <= U+10FFFF) without control characters.
bool is_clean_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f || c == '"' || c == '\\') return false;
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

void expect_words(const std::vector<std::string_view>& words, std::size_t min, std::size_t max, const char* syntax) {
  if (words.size() < min || words.size() > max) fail(std::string("expected '") + syntax + "'");
}

}  // namespace

std::string_view key_name(OverlayKey key) {
  for (const auto& [k, name] : kKeyNames)
    if (k == key) return name;
  throw std::invalid_argument("key_name: unknown key");
}

OverlayKey parse_key(std::string_view name) {
  for (const auto& [k, n] : kKeyNames)
    if (n == name) return k;
  std::string valid;
  for (const auto& entry : kKeyNames) {
    if (!valid.empty()) valid += ' ';
    valid.append(entry.second);
  }
  fail("unknown key '" + std::string(name) + "' (" + valid + ")");
}

InputEvent decode_input_line(std::string_view line) {
  if (line.size() > kMaxInputLineBytes) fail("line longer than " + std::to_string(kMaxInputLineBytes) + " bytes");
  const std::vector<std::string_view> w = words_of(line);
  if (w.empty()) fail("empty event");
  if (w[0] == "mouse") {
    if (w.size() >= 2 && w[1] == "move") {
      expect_words(w, 4, 4, "mouse move X Y");
      return InputEvent::move(static_cast<float>(number_of(w[2], kMaxPointerPx, "x")),
                              static_cast<float>(number_of(w[3], kMaxPointerPx, "y")));
    }
    expect_words(w, 3, 3, "mouse move X Y | mouse press|release BUTTON");
    const bool down = transition_of(w[1]);
    const MouseButton b = button_of(w[2]);
    return down ? InputEvent::press(b) : InputEvent::release(b);
  }
  if (w[0] == "wheel") {
    expect_words(w, 2, 3, "wheel V [H]");
    const double v = number_of(w[1], kMaxWheelNotches, "wheel");
    const double h = w.size() == 3 ? number_of(w[2], kMaxWheelNotches, "wheel") : 0.0;
    return InputEvent::wheel(static_cast<float>(v), static_cast<float>(h));
  }
  if (w[0] == "key") {
    expect_words(w, 3, 3, "key press|release NAME");
    const bool down = transition_of(w[1]);
    const OverlayKey k = parse_key(w[2]);
    return down ? InputEvent::key_down(k) : InputEvent::key_up(k);
  }
  if (w[0] == "text") {
    expect_words(w, 2, 2, "text \"S\"");
    const std::string_view q = w[1];
    if (q.size() < 2 || q.front() != '"' || q.back() != '"') fail("text takes one double-quoted string");
    const std::string_view s = q.substr(1, q.size() - 2);
    if (s.empty() || s.size() > kMaxInputTextBytes)
      fail("text must have 1 to " + std::to_string(kMaxInputTextBytes) + " bytes");
    if (!is_clean_utf8(s)) fail("text must be UTF-8 without control characters, '\"' or '\\'");
    return InputEvent::typed(std::string(s));
  }
  fail("unknown event '" + std::string(w[0]) + "' (mouse, wheel, key, text)");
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

std::string encode_input(const InputEvent& e) {
  auto button = [](MouseButton b) { return b == MouseButton::left ? "left" : b == MouseButton::right ? "right" : "middle"; };
  std::string out;
  switch (e.kind) {
    case InputEvent::Kind::mouse_move:
      if (!std::isfinite(e.x) || !std::isfinite(e.y)) throw std::invalid_argument("encode_input: non-finite pointer");
      out = "mouse move ";
      append_number(out, e.x);
      out += ' ';
      append_number(out, e.y);
      break;
    case InputEvent::Kind::mouse_button:
      out = std::string("mouse ") + (e.down ? "press " : "release ") + button(e.button);
      break;
    case InputEvent::Kind::mouse_wheel:
      if (!std::isfinite(e.x) || !std::isfinite(e.y)) throw std::invalid_argument("encode_input: non-finite wheel");
      out = "wheel ";
      append_number(out, e.y);
      if (e.x != 0.0f) {
        out += ' ';
        append_number(out, e.x);
      }
      break;
    case InputEvent::Kind::key:
      out = std::string("key ") + (e.down ? "press " : "release ") + std::string(key_name(e.key));
      break;
    case InputEvent::Kind::text:
      if (e.text.empty() || e.text.size() > kMaxInputTextBytes || !is_clean_utf8(e.text))
        throw std::invalid_argument("encode_input: text outside the input syntax");
      out = "text \"" + e.text + "\"";
      break;
  }
  return out;
}

}  // namespace ff
