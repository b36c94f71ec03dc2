#pragma once
// The pair geometry of ThrustForce's mean-direction coupling (thrust.hpp), many pairs at a time.
// For satellite k and the others j = first..n-1 of a formation given as coordinate arrays x, y, z
// (R_E): distance[j] = |r_k - r_j| = sqrt((dx^2 + dy^2) + dz^2) and u[j] = (r_k - r_j) / distance[j]
// component by component. These are exactly the IEEE operations of the scalar expressions
// (r[k] - r[j]).norm() and (r[k] - r[j]) / distance with Eigen, so the bits are the same whichever
// path runs (tests/sim/test_thrust_pairs.cpp); with AVX-512F eight pairs go through each instruction
// (the square roots and divisions dominate the cost of the coupling for large formations).
// Coincident pairs (distance 0) give non-finite u; the caller skips them. No allocation.
#include <cstddef>

namespace ff::thrust_pairs {

void unit_vectors(const double* x, const double* y, const double* z, std::size_t k, std::size_t first, std::size_t n,
                  double* ux, double* uy, double* uz, double* distance);

}  // namespace ff::thrust_pairs
