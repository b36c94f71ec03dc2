#pragma once
// The satellite-lane kernels of SphericalHarmonicGravity (spherical_harmonics.hpp): W satellites
// evaluated together, one per lane of a W-double SIMD register, the recursion factors and the
// coefficients shared (broadcast). Each lane performs exactly the operations of the scalar path
// SphericalHarmonicGravity::evaluate_one, in the same order (orders j = 0..last_column in
// increasing j, rows n = j..N in increasing n, IEEE lane-wise arithmetic, no fused multiply-add:
// -ffp-contract=off), so every lane's result is bitwise the scalar result for that satellite
// (tests/test_gravity_batch.cpp). Internal to the sim library.
//
// The kernels are compiled in their own translation units with a target attribute (AVX2: 4
// lanes, AVX-512F: 8 lanes) and chosen at run time from the processor's features, so the build
// stays x86-64 baseline. Nothing here allocates; the kernels read only the tables below.
#include <cstddef>

namespace ff::gravity_lanes {

// One row n of order j: the recursion Ā_nj = alpha u Ā_{n-1,j} - beta Ā_{n-2,j}, the coefficients
// C̄nj, S̄nj and the u-derivative weights of order j - 1 (k_{n,j-1} C̄_{n,j-1}, k_{n,j-1} S̄_{n,j-1}).
struct OrderRow {
  double alpha, beta, c, s, kc, ks;
};

// Read-only view of the precomputed tables of one SphericalHarmonicGravity.
struct Tables {
  int degree;              // N
  int last_column;         // the highest order recurred (min(M + 1, N))
  double mu, radius;       // mu_f and a_f in paper units
  const double* diagonal;  // Ā_jj, j = 0..last_column
  const OrderRow* rows;    // order j's rows n = j..N start at rows + order_start[j]
  const std::size_t* order_start;
};

// Points in SoA form: x[i], y[i], z[i] Earth-fixed (R_E) for lanes i = 0..W-1; writes the
// perturbing potential (GM_E / R_E) and gradient (GM_E / R_E^2) of each lane. Requires r > 0.
// The caller checks the processor (supports_avx2 / supports_avx512) before calling.
void evaluate_avx2(const Tables& t, const double* x, const double* y, const double* z, double* potential,
                   double* gx, double* gy, double* gz);  // W = 4
void evaluate_avx512(const Tables& t, const double* x, const double* y, const double* z, double* potential,
                     double* gx, double* gy, double* gz);  // W = 8
bool supports_avx2();
bool supports_avx512();

}  // namespace ff::gravity_lanes
