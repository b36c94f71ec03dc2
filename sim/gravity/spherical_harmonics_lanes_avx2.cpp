// The 4-lane (avx2) kernels of spherical_harmonics_lanes.hpp. Everything after the target
// pragma is this file's own code (the kernel includes nothing), so only it is built for avx2.
#if defined(__x86_64__)
#include <immintrin.h>  // _mm256_broadcast_pd; its functions carry their own target attributes
#endif

#include "sim/gravity/spherical_harmonics_lanes.hpp"

#if defined(__x86_64__)

namespace ff::gravity_lanes {
bool supports_avx2() { return __builtin_cpu_supports("avx2"); }
}  // namespace ff::gravity_lanes

// GCC takes the target from a pragma; clang (the sanitizer and fuzz build) from an attribute
// applied to every function up to the matching pop.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
#define FF_LANES 4
#define FF_LANES_FUNCTION evaluate_avx2
#define FF_PAIR_FUNCTION evaluate_two_avx2
#include "sim/gravity/spherical_harmonics_lanes_kernel.inc"
#include "sim/gravity/spherical_harmonics_pair_kernel.inc"
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#else
namespace ff::gravity_lanes {
// Not an x86-64 build: supports_avx2() is false, so SphericalHarmonicGravity never calls the kernels.
bool supports_avx2() { return false; }
void evaluate_avx2(const Tables&, const double*, const double*, const double*, double*, double*, double*, double*) {
  __builtin_trap();
}
void evaluate_two_avx2(const PairTables&, const double*, const double*, double*, double*) { __builtin_trap(); }
}  // namespace ff::gravity_lanes
#endif
