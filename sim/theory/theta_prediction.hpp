#pragma once
// The theta period and amplitude of a pair of satellites predicted from its initial osculating states
// alone (docs/THEORY.md, "Prediction from the initial states"):
//  1. mean elements: the first-order J2 short-period term of a (closed form, any e, i and start
//     position) and the short-period term that the thrust itself puts into a2 - a1 are removed; the
//     mean e2 - e1 is the orbit average of the osculating one under J2 (mean_relative_eccentricity);
//  2. the initial drift theta'(0) = -(3/2) n delta_a_mean / a and the start (theta0, phase w0) give the
//     energy of the exact averaged equation (anharmonic_theta.hpp), hence the amplitude t_max;
//  3. the period is the harmonic period times the anharmonic factor R(t_max) times a small J2 term
//     1 + (c0 + c2 cos^2 i) J2 (R_E/a)^2, c0 and c2 fitted to formflight's runs (not derived).
// Pure functions, paper units (R_E, tu, mu = 1).
#include <string>

#include "sim/model_config.hpp"
#include "sim/theory/anharmonic_theta.hpp"
#include "sim/vec3.hpp"

namespace ff::theory {

// Coefficients c0, c2 of the period factor 1 + (c0 + c2 cos^2 i) J2 (R_E/a)^2: a least-squares fit to
// the validation grid (tests/long/test_theta_prediction_grid_full.cpp, docs/THEORY.md), not derived.
inline constexpr double kJ2PeriodConstant = 1.06;
inline constexpr double kJ2PeriodCos2 = -2.74;
// The pair model (theory.hpp) keeps only first order in the eccentricities: below this etilde the
// neglected terms (e^2, delta_a / a, J2 (R_E/a)^2 e, all ~1e-5 in the paper's set-up) are not small.
inline constexpr double kMinimumEtilde = 1e-4;
// Above this t_max = theta_max / etilde the pair passes within a etilde (2 - t_max) = 0.05 a etilde once
// per orbit (7 km in the paper's set-up); the first-order distance model and the averaging are not
// trusted there (the paper's one-thruster run, t_max = 1.94, is still predicted within 0.05 %).
inline constexpr double kMaximumAmplitudeRatio = 1.95;
// Up to this t_max the harmonic period of the paper is within 0.35 % of the anharmonic one
// (R(0.5) = 0.99657 for R12 = eps Delta); above it the harmonic value is only approximate.
inline constexpr double kHarmonicAmplitudeRatio = 0.5;
// Averaging over the orbit needs a theta period much longer than the orbit.
inline constexpr double kMinimumPeriodInOrbits = 20.0;

// a_osc - a_mean of the first-order J2 short-period theory (Kozai 1959, from a' = (2/(n a)) dR/dM):
//   (J2 R^2 / a) [ (a/r)^3 (1 - 3 z^2/r^2) - (1 - e^2)^(-3/2) (1 - (3/2) sin^2 i) ],
// z/r = sin(latitude) = sin i sin u. Elliptic state (throws std::domain_error otherwise).
double j2_short_period_semi_major_axis(const Vec3& r, const Vec3& v, double j2, double radius = 1.0);

// The short-period part of the osculating a2 - a1 that the thrust R12 causes at the start phase w0 and
// t0 = theta0 / etilde (R_E). From a_k' = 2 a^2 v_k . F_k with v ~ n a along-track:
//   (a2 - a1)' = 2 a^2 [(s1 + s2) n dR/dtheta + (s2 - s1) dR/dt / 2],
// s_k = 1 when satellite k thrusts; integrated over w = n t with zero mean. For the paper's start
// (w0 = pi, t0 = 0, both thrusters, R12 = eps Delta) it is (8 pi / (3 sqrt 3)) eps a^3.
double thrust_short_period_delta_a(const ThetaPotential& p, bool thruster_1, bool thruster_2, double t0, double w0);

struct PairStart;
// The mean e2 - e1: the osculating difference averaged over one orbit of the pair under the central
// body and J2 alone (the defining property of first-order mean elements, evaluated numerically
// because the J2 short-period terms of e that differ between the satellites are of order J2 e, as
// large as 0.4 % of etilde in the paper's set-up). dop853 at 1e-13, 64 samples. For j2 = 0 the
// osculating difference.
Vec3 mean_relative_eccentricity(const PairStart& start);

// The initial state of the pair and the physics that acts on it.
struct PairStart {
  Vec3 r1, v1, r2, v2;
  double j2 = 0.0;  // zonal J2 in paper units (0 for a point mass)
  std::vector<PowerTerm> terms;
  bool thruster_1 = true, thruster_2 = true;
};

struct ThetaPrediction {
  bool valid = false;
  std::string reason;                  // why not valid (empty when valid)
  std::string flag;                    // the reason in a few words, for displays (the overlay)
  double a_mean = 0.0;                 // (a1 + a2) / 2 of the mean elements, R_E
  double delta_a_osculating = 0.0;     // a2 - a1 osculating, R_E
  double delta_a_j2_offset = 0.0;      // mean minus osculating a2 - a1 from J2, R_E
  double delta_a_thrust_offset = 0.0;  // mean minus osculating a2 - a1 from the thrust, R_E
  double delta_a_mean = 0.0;           // R_E
  double etilde = 0.0, theta0_rad = 0.0, phase_w0_rad = 0.0, theta_rate0_rad_per_tu = 0.0;
  double inclination_rad = 0.0;
  double thrusters_factor = 0.0;
  double amplitude_ratio = 0.0;  // t_max = theta_max / etilde
  double amplitude_rad = 0.0;    // theta_max
  double harmonic_period_tu = 0.0, anharmonic_factor = 0.0, j2_period_factor = 0.0, period_tu = 0.0;
};

// Never throws for physical reasons: a start the theory does not cover gives valid = false and the
// reason (no thruster, omega^2 <= 0, etilde too small, amplitude at the collision limit, thrust too
// strong for averaging), with every number computed up to that point. Non-elliptic states throw
// std::domain_error.
ThetaPrediction predict_theta(const PairStart& start);

}  // namespace ff::theory
