#pragma once
// The exact averaged equation of theta, beyond its harmonic (small-amplitude) limit.
//
// With t = theta / etilde, the averaged equation of sim/theory/theory.hpp, theta'' = -(k / a^2) d<R12>/dtheta,
// becomes t'' = -dV/dt with the potential (1/tu^2)
//   V(t) = k / (a etilde)^2 <R12>(t) = k sum_n c_n (a etilde)^(n-2) F_n(t),
// F_n the mean distance function of sim/theory/theory.hpp (F_1 for the paper's constant thrust). V is even in
// t, so the motion is a symmetric oscillation between -t_max and t_max with
//   energy      E = t'^2 / 2 + V(t) = V(t_max),
//   period      T(t_max) = 4 Int_0^t_max dt / sqrt(2 (V(t_max) - V(t))),
// and V''(0) = omega^2 of the harmonic theory (theory::theta_omega_squared), so T -> 2 pi / omega as
// t_max -> 0. The substitution t = t_max sin(phi) removes the endpoint singularity:
//   T = 4 Int_0^(pi/2) t_max cos(phi) / sqrt(2 (V(t_max) - V(t_max sin phi))) dphi,
// whose integrand is analytic on [0, pi/2]; Gauss-Legendre quadrature converges geometrically. The
// difference V(t_max) - V(t) is one quadrature of the difference of the integrands, computed without
// cancellation (theory::scaled_mean_distance_power_difference), so small amplitudes keep their digits.
// At |t| = 2 the satellites collide once per orbit (sim/theory/theory.hpp): V is not analytic there, so
// amplitudes are accepted only below kCollisionAmplitudeRatio.
// Pure functions: no I/O, no state.
#include <span>
#include <vector>

#include "sim/model_config.hpp"

namespace ff::theory {

// t = 2: theta / etilde at which the pair collides once per orbit (Delta = 0 at w = -pi/2).
inline constexpr double kCollisionAmplitudeRatio = 2.0;

// theta_amplitude_ratio searches t_max below this (0.025 etilde before the collision).
inline constexpr double kAmplitudeSearchLimit = 1.975;

// The pair's averaged potential: a (R_E) > 0, etilde > 0, terms of R12 (model_config.hpp), and the
// thrusters factor k (theory::kBothThrustersFactor or kOneThrusterFactor).
struct ThetaPotential {
  double a = 1.0;
  double etilde = 0.02;
  std::vector<PowerTerm> terms;
  double thrusters_factor = 6.0;
};

// V(t) in 1/tu^2 for finite t with |t| < 2 (throws std::domain_error where the quadrature of F_n
// fails, std::invalid_argument for a bad potential).
double theta_potential(const ThetaPotential& p, double t);

// t_max of the oscillation through (t0, t0_rate_per_tu): the root of V(t_max) = t0'^2/2 + V(t0) in
// [|t0|, kAmplitudeSearchLimit). Throws std::domain_error when the energy is not reached there (the
// motion comes within 0.025 etilde of the collision limit t = 2, or V does not restore theta).
// Bisection to 1e-13 in t.
double theta_amplitude_ratio(const ThetaPotential& p, double t0, double t0_rate_per_tu);

// T(t_max) in tu for 0 <= t_max < 2 (t_max = 0: the harmonic period 2 pi / omega). Gauss-Legendre
// with 32, 64, ... nodes until two estimates agree to 1e-12 (relative; V(t_max) - V(t) comes from one
// quadrature of the difference, free of cancellation); throws std::domain_error when
// omega^2 <= 0 or 1024 nodes do not converge.
double anharmonic_period_tu(const ThetaPotential& p, double t_max);

// T(t_max) omega / (2 pi): the factor by which the amplitude shortens the harmonic period
// (1 at t_max = 0, 0.9855 at t_max = 1 and about 0.914 near 2 for the paper's R12 = eps Delta).
double anharmonic_period_factor(const ThetaPotential& p, double t_max);

}  // namespace ff::theory
