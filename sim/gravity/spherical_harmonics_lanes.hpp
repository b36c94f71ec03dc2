#pragma once
// The satellite-lane kernels of SphericalHarmonicGravity (spherical_harmonics.hpp): W satellites
// evaluated together, one per lane of a W-double SIMD register, the recursion factors and the
// coefficients shared (broadcast). Each lane performs exactly the operations of the scalar path
// SphericalHarmonicGravity::evaluate_one, in the same order (orders j = 0..last_column in
// increasing j, rows n = j..N in increasing n, IEEE lane-wise arithmetic, no fused multiply-add:
// -ffp-contract=off), so every lane's result is bitwise the scalar result for that satellite
// (tests/sim/test_gravity_batch.cpp). Internal to the sim library.
//
// The kernels are compiled in their own translation units with a target attribute (AVX2: 4
// lanes, AVX-512F with VL: 8 lanes) and chosen at run time from the processor's features, so the build
// stays x86-64 baseline. Nothing here allocates; the kernels read only the tables below.
#include <cstddef>

namespace ff::gravity_lanes {

// One row n of order j: the recursion Ā_nj = alpha u Ā_{n-1,j} - beta Ā_{n-2,j}, the coefficients
// C̄nj, S̄nj and the u-derivative weights of order j - 1 (k_{n,j-1} C̄_{n,j-1}, k_{n,j-1} S̄_{n,j-1}).
struct OrderRow {
  double alpha, beta, c, s, kc, ks;
};

// Two orders side by side (the single-satellite layout of SphericalHarmonicGravity): pair p holds
// orders j = 2p (slot 0) and j + 1 (slot 1), rows n = 2p..N in increasing n. Slot 1 is zero in
// row n = 2p, where its order has not begun, and everywhere when j + 1 > last_column.
struct alignas(16) PairRow {
  double alpha[2], beta[2];  // Ā_nj = alpha u Ā_{n-1,j} - beta Ā_{n-2,j}
  double c[2], s[2];         // C̄nj, S̄nj (zero for n < 2 and for j > M)
  double kc[2], ks[2];       // k_{n,j-1} C̄_{n,j-1}, k_{n,j-1} S̄_{n,j-1}: d/du of order j - 1
};

// Read-only view of the pair tables: pair p's rows start at rows + p (N + 2 - p).
struct PairTables {
  int degree, last_column, pairs;
  double mu, radius;
  const double* diagonal;
  const PairRow* rows;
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
void evaluate_avx2(const Tables& t, const double* x, const double* y, const double* z, double* potential, double* gx,
                   double* gy, double* gz);  // W = 4
void evaluate_avx512(const Tables& t, const double* x, const double* y, const double* z, double* potential, double* gx,
                     double* gy, double* gz);  // W = 8
// Two satellites (Earth-fixed r0, r1, R_E) in the single-satellite layout, two orders per satellite
// in four lanes: potential[0..1], gradient[0..5] (x, y, z of each). Requires r > 0. The AVX-512
// build of the same code (AVX-512VL: 32 registers) avoids spilling the sums.
void evaluate_two_avx2(const PairTables& t, const double* r0, const double* r1, double* potential, double* gradient);
void evaluate_two_avx512(const PairTables& t, const double* r0, const double* r1, double* potential, double* gradient);
bool supports_avx2();
bool supports_avx512();

}  // namespace ff::gravity_lanes
