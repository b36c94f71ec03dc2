#pragma once
// Determinism hashes of replays and live sessions (docs/REPLAY.md, "Hashes"): 64-bit FNV-1a over
// exact bytes, so two runs agree only when every bit agrees.
//   - state_hash: t_tu, then every satellite's r and v (x, y, z each), as IEEE-754 doubles in
//     little-endian byte order, satellites in order. Independent of rendering.
//   - image_hash: the RGBA bytes of a frame as written (top row first).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "sim/snapshot.hpp"

namespace ff {

inline constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;

// Feeds `bytes` into a running FNV-1a 64 hash `h` (start from kFnvOffsetBasis).
std::uint64_t fnv1a64(std::uint64_t h, std::span<const std::uint8_t> bytes);
std::uint64_t state_hash(const Snapshot& snapshot);
std::uint64_t image_hash(std::span<const std::uint8_t> rgba);
// 16 lower-case hex digits.
std::string hash_hex(std::uint64_t h);

}  // namespace ff
