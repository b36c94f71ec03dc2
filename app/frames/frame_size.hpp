#pragma once
// The --size option of render and bench: "WIDTHxHEIGHT" with even sides from 2 to 16384
// (yuv420p halves both sides; 16384 is the renderbuffer limit of llvmpipe).
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace ff {

// Throws std::invalid_argument with a message naming the option and the value.
inline std::pair<int, int> parse_frame_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X'))
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT, got \"" + text + "\"");
  if (w < 2 || h < 2 || w > 16384 || h > 16384 || w % 2 || h % 2)
    throw std::invalid_argument("--size " + text + ": need even sides from 2 to 16384");
  return {w, h};
}

}  // namespace ff
