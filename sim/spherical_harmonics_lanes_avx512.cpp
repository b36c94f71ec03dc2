// The 8-lane (avx512) kernel of spherical_harmonics_lanes.hpp. Everything after the target
// pragma is this file's own code (the kernel includes nothing), so only it is built for avx512.
#include "sim/spherical_harmonics_lanes.hpp"

namespace ff::gravity_lanes {
bool supports_avx512() { return __builtin_cpu_supports("avx512f"); }
}  // namespace ff::gravity_lanes

#pragma GCC push_options
#pragma GCC target("avx512f")
#define FF_LANES 8
#define FF_LANES_FUNCTION evaluate_avx512
#include "sim/spherical_harmonics_lanes_kernel.inc"
#pragma GCC pop_options
