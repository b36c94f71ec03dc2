#pragma once
// The paper's averaged (secular) theory of the mean-longitude difference theta of two
// co-planar, low-eccentricity satellites pushed apart by weak thrusters (Mikkola & Prioroc,
// "Analytical approximations" and "Equations of motion"). Every coefficient is computed by
// quadrature here; none is typed in. Pure functions: no I/O, no state.
//
// Model. With etilde = |e2 - e1| and w = M + const, the separation is (paper's eq. deltamato)
//   Delta^2 = a^2 (etilde^2 cos^2 w + (theta + 2 etilde sin w)^2).
// Write t = theta / etilde and f(w; t) = Delta / (a etilde) = sqrt(cos^2 w + (t + 2 sin w)^2), so
//   <Delta^n> = (a etilde)^n F_n(t),   F_n(t) = (1/2pi) Int_0^2pi f^n dw.
// Differentiating the integrand twice in t (no finite differences):
//   d^2/dt^2 f^n = n f^(n-4) (f^2 + (n-2)(t + 2 sin w)^2),
//   F_n''(0) = n < f0^(n-4) (1 + (4n - 5) sin^2 w) >,   f0^2 = 1 + 3 sin^2 w.
// Since d^2/dtheta^2 <Delta^n> = a^n etilde^(n-2) F_n''(t), F_n''(0) is the second theta-derivative
// of etilde^(2-n) <Delta^n> at theta = 0 with a = 1: the quantity of the paper's Fig. 7.
//
// theta equation. theta = lambda2 - lambda1, theta' ~ n2 - n1 = -(3/2) n (a2 - a1)/a, and the
// Lagrange equation a_k' = (2/(n a)) dR_k/dM_k give theta'' = -(3/a^2) (dR_2/dM2 - dR_1/dM1),
// where R_k is the perturbing function acting on satellite k. A thruster on satellite k that
// pushes it along the separation with R12 = sum c_n Delta^n has R_k = <R12>, and since
// theta = M2 - M1 + ..., dR/dM2 = +dR/dtheta and dR/dM1 = -dR/dtheta. (The paper writes
// dR/dM1 = -dR/dM2 = dR/dtheta; the sign of that identity is swapped, the result -6/a^2 dR/dtheta
// is the same.) Hence
//   both thrusters: theta'' = -(6/a^2) d<R12>/dtheta,   one thruster: theta'' = -(3/a^2) d<R12>/dtheta,
// and near theta = 0 (even in theta) theta'' = -omega^2 theta with
//   omega^2 = k sum_n c_n a^(n-2) etilde^(n-2) F_n''(0),   k = 6 (both) or 3 (one).
// For n = 1, c_1 = eps: omega^2 = 6 F_1''(0) eps / (a etilde) = 1.711 eps / (a etilde) (paper's eq.
// thetaeqs), and the one-thruster period is sqrt(2) times longer. With one thruster the dR/da and
// dR/de terms of M' and omega' act on one satellite only; they add a theta-independent drift to
// theta' (absorbed by a constant offset of a2 - a1) and terms of order theta * theta', so they do
// not change omega to linear order. The pair theory says nothing about N > 2, where thrust
// directions mix several neighbours.
//
// Quadrature. The integrands are smooth and 2pi-periodic in w, so the trapezoid rule converges
// geometrically (error ~ exp(-N d), d = distance of the nearest complex singularity from the real
// axis: d = asinh(1/sqrt 3) = 0.549 for |t| < sqrt 3, so 64 nodes reach rounding and the
// doubling stops at 128). The node count starts at 32 and doubles (reusing all earlier nodes)
// until two successive estimates differ by at most 1e-15 times the mean of |integrand|; the
// finer estimate is returned. Sums are compensated (Neumaier).
// At |t| = 2 the satellites collide once per orbit (f = 0 at w = -/+ pi/2): f^n is no longer
// smooth (except for even n > 0), convergence becomes algebraic, and for n <= -1 the mean
// diverges. If 2^20 nodes do not reach the tolerance, or the integrand is not finite,
// std::domain_error is thrown (in practice at |t| = 2 for most n). Just inside, convergence is
// still geometric but slower (t = 1.99: a few thousand nodes, a few ms).
#include <span>

#include "sim/model_config.hpp"

namespace ff::theory {

// omega^2 factor k for two satellites: both carry a thruster (6) or only one does (3).
inline constexpr double kBothThrustersFactor = 6.0;
inline constexpr double kOneThrusterFactor = 3.0;

// Terms of R12 are ff::PowerTerm (model_config.hpp): c * Delta^power with Delta in R_E and R12 in
// R_E^2/tu^2, so c is in R_E^(2-power)/tu^2; for power 1, c = eps is the acceleration in GM_E/R_E^2.

// F_n(t) = <(Delta / (a etilde))^n> at t = theta / etilde. n finite and != 0, t finite.
// Throws std::invalid_argument for bad arguments, std::domain_error if the quadrature fails
// (at |t| = 2, see above).
double scaled_mean_distance_power(double n, double t);
// F_n(t_a) - F_n(t_b) from one quadrature of the difference of the integrands, computed without
// cancellation, so it keeps its relative accuracy when t_a and t_b are close. Same ranges.
double scaled_mean_distance_power_difference(double n, double t_a, double t_b);
// F_n''(t), the second t-derivative of the above, from the differentiated integrand. Same ranges.
double scaled_mean_distance_power_d2(double n, double t);

// <Delta^n> in R_E^n for a > 0 (R_E), etilde > 0, theta (rad) finite: (a etilde)^n F_n(theta/etilde).
double mean_distance_power(double n, double a, double etilde, double theta_rad);

// <Delta> / (a etilde) at theta = 0 = F_1(0) = 1.5420... (paper: 1.542).
double mean_delta_coeff();
// Coefficient of theta^2 / etilde in <Delta> / a: F_1''(0) / 2 = 0.1426... (paper: 0.1426).
double theta2_coeff();
// 6 F_1''(0) = 1.711... : theta'' = -theta_ddot_coeff * eps * theta / (a etilde) (paper: 1.711).
double theta_ddot_coeff();
// F_n''(0): the paper's Fig. 7 as a function of the power n (finite, != 0); positive for every n tested
// (the table -4..4 and n = +-1e-3; it vanishes like n^2 as n -> 0).
double d2_by_power(double n);

// omega^2 (1/tu^2) of theta'' = -omega^2 theta: k sum_n c_n a^(n-2) etilde^(n-2) F_n''(0).
// a > 0 in R_E, etilde > 0, terms non-empty, thrusters_factor > 0 (kBothThrustersFactor or
// kOneThrusterFactor). May be <= 0 when negative coefficients dominate (no restoring force).
double theta_omega_squared(double a, double etilde, std::span<const PowerTerm> terms, double thrusters_factor);
// omega = sqrt(omega^2) in rad/tu. Throws std::domain_error if omega^2 <= 0.
double theta_angular_frequency(double a, double etilde, std::span<const PowerTerm> terms, double thrusters_factor);
// 2 pi / omega in tu. Throws std::domain_error if omega^2 <= 0.
double theta_period_tu(double a, double etilde, std::span<const PowerTerm> terms, double thrusters_factor);

// Same with the semi-major axis in km (converted with R_E = 6378.137 km; Delta stays in R_E in
// the terms' units).
double theta_angular_frequency_km(double a_km, double etilde, std::span<const PowerTerm> terms,
                                  double thrusters_factor);
double theta_period_tu_km(double a_km, double etilde, std::span<const PowerTerm> terms, double thrusters_factor);

}  // namespace ff::theory
