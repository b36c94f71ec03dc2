#pragma once
// The input channel of `formflight live`: a person's pointer, wheel and keyboard events as text,
// one event per line, in the replay format's input syntax (docs/REPLAY.md "Input events", read by
// parse_input_statement in app/replay/replay_parser.hpp; docs/LIVE.md "Input events"):
//   mouse move X Y            pointer at frame pixel (X, Y), top-down, |X|, |Y| <= 100000
//   mouse press|release left|right|middle
//   wheel V [H]               notches, vertical (+ = away from the person) and horizontal, |V|, |H| <= 100
//   key press|release NAME    NAME: tab left right up down page_up page_down home end insert delete
//                             backspace space enter escape keypad_enter a c v x y z ctrl shift alt super
//   text "S"                  typed UTF-8, 1..64 bytes, no control characters (\" and \\ escape)
// A line ends with "\n" (a final line may lack it; "\r\n" is accepted); empty lines are skipped.
// Decoding is strict and all-or-nothing: a body with any malformed line, more than kMaxInputEvents
// events, a line over kMaxInputLineBytes or a body over kMaxInputBodyBytes is rejected as a whole
// (InputDecodeError, naming the line), so a bad request has no effect. The recorder writes the
// events back with input_statement (app/replay/replay_recorder.hpp).
#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "render/overlay_input.hpp"

namespace ff {

inline constexpr std::size_t kMaxInputBodyBytes = 4096;
inline constexpr std::size_t kMaxInputEvents = 64;
inline constexpr std::size_t kMaxInputLineBytes = 128;
inline constexpr std::size_t kMaxInputTextBytes = 64;
inline constexpr double kMaxPointerPx = 100000.0;
inline constexpr double kMaxWheelNotches = 100.0;

class InputDecodeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Decodes one event line (without its line end). Throws InputDecodeError naming the problem.
render::InputEvent decode_input_line(std::string_view line);
// Decodes a request body of event lines (see the header comment). Throws InputDecodeError
// "line N: ..." for the first bad line, or naming the exceeded limit.
std::vector<render::InputEvent> decode_input_body(std::string_view body);

}  // namespace ff
