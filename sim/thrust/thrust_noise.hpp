#pragma once
// The fixed pointing bias of each thruster: a portable random source whose bits are the same with
// every compiler and standard library (std::mt19937_64 is portable too, but the std::uniform_*
// distributions on top of it are not), and the per-satellite direction factors drawn from it.
#include <cstddef>
#include <cstdint>

#include "sim/vec3.hpp"

namespace ff {

// SplitMix64 (G. L. Steele, D. Lea, C. H. Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014; the finalizer constants are those of S. Vigna's public-domain reference version).
// Period 2^64; every seed, including 0, is valid.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}

  constexpr std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  // Uniform on [-1, 1) with 53 random bits: (top 53 bits) * 2^-52 - 1, exact in double.
  constexpr double uniform_pm1() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; }

 private:
  std::uint64_t state_;
};

// The direction factors (1 + noise u_x, 1 + noise u_y, 1 + noise u_z) of satellite k (0-based) for
// a seed: the generator is seeded once with `seed` and satellite k takes draws 3k, 3k+1, 3k+2, so a
// satellite's factors do not depend on how many satellites follow it. noise in [0, 1) keeps every
// factor positive (a direction cosine is scaled, never flipped).
inline Vec3 thrust_direction_factors(std::uint64_t seed, std::size_t k, double noise) {
  SplitMix64 generator(seed);
  for (std::size_t skip = 0; skip < 3 * k; ++skip) generator.next();
  Vec3 factors;
  for (int axis = 0; axis < 3; ++axis) factors[axis] = 1.0 + noise * generator.uniform_pm1();
  return factors;
}

}  // namespace ff
