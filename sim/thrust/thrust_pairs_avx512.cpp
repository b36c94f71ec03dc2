// thrust_pairs.hpp: a scalar loop, and an AVX-512F loop chosen at run time when the processor has it.
#if defined(__x86_64__)
#include <immintrin.h>  // its functions carry their own target attributes
#endif

#include "sim/thrust/thrust_pairs.hpp"

#include <cmath>

namespace ff::thrust_pairs {

namespace {

// The scalar expressions, pair by pair (also the tail of the vector loop).
void unit_vectors_scalar(const double* x, const double* y, const double* z, std::size_t k, std::size_t first,
                         std::size_t n, double* ux, double* uy, double* uz, double* distance) {
  for (std::size_t j = first; j < n; ++j) {
    const double dx = x[k] - x[j], dy = y[k] - y[j], dz = z[k] - z[j];
    const double d = std::sqrt((dx * dx + dy * dy) + dz * dz);
    distance[j] = d;
    ux[j] = dx / d;
    uy[j] = dy / d;
    uz[j] = dz / d;
  }
}

#if defined(__x86_64__)
__attribute__((target("avx512f"))) void unit_vectors_avx512(const double* x, const double* y, const double* z,
                                                            std::size_t k, std::size_t first, std::size_t n, double* ux,
                                                            double* uy, double* uz, double* distance) {
  const __m512d xk = _mm512_set1_pd(x[k]), yk = _mm512_set1_pd(y[k]), zk = _mm512_set1_pd(z[k]);
  std::size_t j = first;
  for (; j + 8 <= n; j += 8) {
    const __m512d dx = _mm512_sub_pd(xk, _mm512_loadu_pd(x + j));
    const __m512d dy = _mm512_sub_pd(yk, _mm512_loadu_pd(y + j));
    const __m512d dz = _mm512_sub_pd(zk, _mm512_loadu_pd(z + j));
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    // All lanes masked in: the same square root, without _mm512_sqrt_pd's undefined source that
    // GCC 12 warns about.
    const __m512d d = _mm512_mask_sqrt_pd(d2, 0xFF, d2);
    _mm512_storeu_pd(distance + j, d);
    _mm512_storeu_pd(ux + j, _mm512_div_pd(dx, d));
    _mm512_storeu_pd(uy + j, _mm512_div_pd(dy, d));
    _mm512_storeu_pd(uz + j, _mm512_div_pd(dz, d));
  }
  unit_vectors_scalar(x, y, z, k, j, n, ux, uy, uz, distance);
}

const bool kHasAvx512 = __builtin_cpu_supports("avx512f");
#endif

}  // namespace

void unit_vectors(const double* x, const double* y, const double* z, std::size_t k, std::size_t first, std::size_t n,
                  double* ux, double* uy, double* uz, double* distance) {
#if defined(__x86_64__)
  if (kHasAvx512) {
    unit_vectors_avx512(x, y, z, k, first, n, ux, uy, uz, distance);
    return;
  }
#endif
  unit_vectors_scalar(x, y, z, k, first, n, ux, uy, uz, distance);
}

}  // namespace ff::thrust_pairs
