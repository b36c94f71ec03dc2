#pragma once
// Ordinate coefficients of the 8th-order Gauss-Jackson (summed Stormer-Cowell) method and of
// its companion summed Adams formula for the velocity, derived from generating functions.
//
// With f_j = r''(t_j) on a grid of step h, the sums
//     S1_j = S1_{j-1} + f_j,      S2_j = S2_{j-1} + S1_{j-1},
// and the backward difference operator nabla, the exact operator identities
//     r = h^2 D^-2 f = h^2 nabla^-2 G(nabla) f,   G(z) = (z / -ln(1 - z))^2
//     v = h   D^-1 f = h   nabla^-1 g(nabla) f,   g(z) =  z / -ln(1 - z)
// give, for the node e - p of a window of 9 nodes e-8..e,
//     r_{e-p} = h^2 (S2_{e-p} + [(1 - z)^p H(z)]_8 (nabla) f_e),   H(z) = (G(z) - 1 + z) / z^2
//     v_{e-p} = h   (S1_{e-p} + [(1 - z)^p K(z)]_8 (nabla) f_e),   K(z) = (g(z) - 1) / z
// where [.]_8 keeps the powers z^0..z^8 (exact when f is a polynomial of degree 8 on the
// window). p = 0 is the corrector at the newest node, p = -1 the predictor of the next node,
// p = 1..8 the mid-window formulas of the start-up. Expanding nabla^k f_e in ordinates gives
// the weights below. This is the construction of M. M. Berry and L. M. Healy,
// "Implementation of Gauss-Jackson integration for orbit propagation", J. Astronaut. Sci.
// 52(3), 331-357 (2004), with sums defined so that S2_{j+1} needs only f up to f_j.
#include <array>

namespace ff::gauss_jackson {

inline constexpr int kOrder = 8;
inline constexpr int kPoints = kOrder + 1;  // nodes in a window

struct Coefficients {
  // position[p + 1][m]: weight of f_{e-8+m} in r_{e-p}, p = -1..8.
  std::array<std::array<double, kPoints>, kPoints + 1> position{};
  // velocity[p][m]: weight of f_{e-8+m} in v_{e-p}, p = 0..8.
  std::array<std::array<double, kPoints>, kPoints> velocity{};
  // The difference-form series H_k and K_k (k = 0..8), for tests against published values.
  std::array<double, kPoints> h_series{};
  std::array<double, kPoints> k_series{};
};

// Computed once (in long double) on first use; thread-safe (function-local static).
const Coefficients& coefficients();

}  // namespace ff::gauss_jackson
