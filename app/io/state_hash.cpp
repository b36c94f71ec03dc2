#include "app/io/state_hash.hpp"

#include <array>
#include <bit>
#include <cstdio>
#include <cstring>

namespace ff {
namespace {

std::uint64_t feed_double(std::uint64_t h, double x) {
  std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  std::array<std::uint8_t, 8> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(bits >> (8 * i));  // little endian on any host
  return fnv1a64(h, bytes);
}

}  // namespace

std::uint64_t fnv1a64(std::uint64_t h, std::span<const std::uint8_t> bytes) {
  constexpr std::uint64_t kPrime = 0x100000001b3ull;
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= kPrime;
  }
  return h;
}

std::uint64_t state_hash(const Snapshot& snapshot) {
  std::uint64_t h = feed_double(kFnvOffsetBasis, snapshot.t_tu);
  for (std::size_t k = 0; k < snapshot.r.size(); ++k) {
    for (int i = 0; i < 3; ++i) h = feed_double(h, snapshot.r[k][i]);
    for (int i = 0; i < 3; ++i) h = feed_double(h, snapshot.v[k][i]);
  }
  return h;
}

std::uint64_t image_hash(std::span<const std::uint8_t> rgba) { return fnv1a64(kFnvOffsetBasis, rgba); }

std::string hash_hex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace ff
