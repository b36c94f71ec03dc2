// Unit tests of the anharmonic theory and of the mean elements behind the theta prediction
// (sim/theory/anharmonic_theta.hpp, sim/theory/theta_prediction.hpp), each against an independent reference.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/force_model.hpp"
#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/integrator.hpp"
#include "sim/kepler.hpp"
#include "sim/theory/anharmonic_theta.hpp"
#include "sim/theory/theory.hpp"
#include "sim/theory/theta_prediction.hpp"
#include "sim/units.hpp"

namespace ff::theory {
namespace {

ThetaPotential potential_of_power(double n, double c = 1e-6) {
  return ThetaPotential{7000.0 / units::earth_radius_km, 0.02, {PowerTerm{n, c}}, kBothThrustersFactor};
}

// R12 = c Delta^2: F_2(t) = 5/2 + t^2 exactly (sim/theory/theory.hpp), a harmonic potential, so the period
// cannot depend on the amplitude.
TEST(AnharmonicTheta, QuadraticPotentialIsExactlyHarmonic) {
  const ThetaPotential p = potential_of_power(2.0);
  for (double t_max : {0.01, 0.5, 1.0, 1.5, 1.9}) EXPECT_NEAR(anharmonic_period_factor(p, t_max), 1.0, 1e-9) << t_max;
  // Designed to fail: the paper's R12 = eps Delta is not harmonic at the same amplitude.
  EXPECT_GT(std::abs(anharmonic_period_factor(potential_of_power(1.0), 1.5) - 1.0), 1e-2);
}

// R12 = c Delta^4: F_4(t) = t^4 + 13 t^2 + 59/8 (average of (1 + t^2 + 3 sin^2 w + 4 t sin w)^2), so
// t'' = -dV/dt is Duffing's equation with omega^2 = 26 q and beta = 4 q (q = 6 c (a etilde)^2), whose
// period is 4 K(k) / sqrt(omega^2 + beta A^2), k^2 = beta A^2 / (2 (omega^2 + beta A^2)).
TEST(AnharmonicTheta, QuarticPotentialMatchesTheDuffingPeriod) {
  const ThetaPotential p = potential_of_power(4.0);
  const double q = kBothThrustersFactor * 1e-6 * std::pow(p.a * p.etilde, 2.0);
  EXPECT_NEAR(theta_potential(p, 1.0) - theta_potential(p, 0.0), q * 14.0, 1e-12 * q);
  for (double amplitude : {0.3, 1.0, 1.8}) {
    const double omega2 = 26.0 * q, beta = 4.0 * q;
    const double k = std::sqrt(beta * amplitude * amplitude / (2.0 * (omega2 + beta * amplitude * amplitude)));
    const double reference = 4.0 * std::comp_ellint_1(k) / std::sqrt(omega2 + beta * amplitude * amplitude);
    EXPECT_NEAR(anharmonic_period_tu(p, amplitude) / reference, 1.0, 1e-9) << amplitude;
  }
}

// The paper's potential: R falls from 1 with the amplitude (0.9855 at t_max = 1; docs/THEORY.md).
TEST(AnharmonicTheta, PaperPotentialFactorFallsWithTheAmplitude) {
  const ThetaPotential p = potential_of_power(1.0);
  EXPECT_NEAR(anharmonic_period_factor(p, 1e-3), 1.0, 1e-6);
  EXPECT_NEAR(anharmonic_period_factor(p, 1.0), 0.98553, 2e-5);
  double previous = 1.0;
  for (double t_max = 0.25; t_max < 1.96; t_max += 0.25) {
    const double factor = anharmonic_period_factor(p, t_max);
    EXPECT_LT(factor, previous) << t_max;
    previous = factor;
  }
  EXPECT_THROW(anharmonic_period_tu(p, 2.0), std::invalid_argument);
}

// For a harmonic potential the energy integral gives t_max = |t'(0)| / omega exactly.
TEST(AnharmonicTheta, AmplitudeFromTheEnergyOfAHarmonicPotential) {
  const ThetaPotential p = potential_of_power(2.0);
  const double omega = std::sqrt(theta_omega_squared(p.a, p.etilde, p.terms, p.thrusters_factor));
  EXPECT_NEAR(theta_amplitude_ratio(p, 0.0, 1.2 * omega), 1.2, 1e-12);
  EXPECT_NEAR(theta_amplitude_ratio(p, 0.6, 0.0), 0.6, 1e-12);  // at rest: the start is the turning point
  EXPECT_THROW(theta_amplitude_ratio(potential_of_power(1.0), 0.0, 1.0), std::domain_error);  // collides
}

// The thrust's short-period a2 - a1 at the paper's start (w0 = pi, t0 = 0): the closed form
// -(8/sqrt 3) eps a^3 asin((sqrt 3 / 2) cos w0) derived in docs/THEORY.md, and zero at w0 = pi/2.
TEST(ThetaPrediction, ThrustShortPeriodMatchesItsClosedForm) {
  const ThetaPotential p = potential_of_power(1.0);
  const double scale = 1e-6 * p.a * p.a * p.a;
  const double paper = 8.0 * units::pi / (3.0 * std::sqrt(3.0)) * scale;
  EXPECT_NEAR(thrust_short_period_delta_a(p, true, true, 0.0, units::pi), paper, 1e-12 * paper);
  EXPECT_NEAR(thrust_short_period_delta_a(p, true, true, 0.0, 0.5 * units::pi), 0.0, 1e-12 * paper);
  const double w0 = 0.7;
  const double closed = -8.0 / std::sqrt(3.0) * scale * std::asin(0.5 * std::sqrt(3.0) * std::cos(w0));
  EXPECT_NEAR(thrust_short_period_delta_a(p, true, true, 0.0, w0), closed, 1e-12 * paper);
  // One thruster: half the coupling term plus a^2 (R(w0) - <R>) = eps a^3 etilde (1 - F_1(0)) at w0 = pi.
  const double one = 0.5 * paper + scale * p.etilde * (1.0 - mean_delta_coeff());
  EXPECT_NEAR(thrust_short_period_delta_a(p, false, true, 0.0, units::pi), one, 1e-12 * paper);
}

// a_osc - a_mean of J2 against the orbit average of the osculating a along a J2 orbit (dop853 at
// 1e-13): they agree to second order in J2 (a few 1e-3 of the term). i = 50 deg, start at u = 70 deg.
TEST(ThetaPrediction, J2ShortPeriodOfAMatchesTheOrbitAverage) {
  KeplerElements el;
  el.a = 7000.0 / units::earth_radius_km;
  el.e = 0.01;
  el.i_rad = 50.0 * units::deg;
  el.argp_rad = 30.0 * units::deg;
  el.mean_anomaly_rad = 40.0 * units::deg;
  const CartesianState s = elements_to_state(el);
  ForceSum forces;
  forces.add(std::make_unique<PointMass>());
  forces.add(std::make_unique<J2Gravity>());
  Acceleration acceleration(forces);
  FormationState state{0.0, {s.r}, {s.v}};
  IntegratorOptions options;
  options.tolerance = 1e-13;
  const auto integrator = make_integrator("dop853", acceleration, state, options);
  const double period = units::two_pi * std::pow(el.a, 1.5);
  constexpr int kSamples = 256;
  double sum = 0.5 * semi_major_axis(s.r, s.v);
  for (int j = 1; j <= kSamples; ++j) {
    ASSERT_EQ(integrator->advance_to(period * j / kSamples, state), RunStatus::ok);
    sum += (j == kSamples ? 0.5 : 1.0) * semi_major_axis(state.r[0], state.v[0]);
  }
  const double measured = semi_major_axis(s.r, s.v) - sum / kSamples;
  const double predicted = j2_short_period_semi_major_axis(s.r, s.v, units::j2_paper);
  EXPECT_NEAR(predicted, measured, 5e-3 * std::abs(predicted));
  // Designed to fail: the same term at another point of the orbit is far off.
  KeplerElements other = el;
  other.mean_anomaly_rad += 0.5;
  const CartesianState o = elements_to_state(other);
  EXPECT_GT(std::abs(j2_short_period_semi_major_axis(o.r, o.v, units::j2_paper) - measured), 0.05 * std::abs(measured));
}

TEST(ThetaPrediction, TwoBodyMeanEccentricityIsTheOsculatingOne) {
  KeplerElements e1, e2;
  e1.a = e2.a = 1.1;
  e1.e = e2.e = 0.01;
  e2.argp_rad = units::pi;
  e2.mean_anomaly_rad = -units::pi;
  const CartesianState s1 = elements_to_state(e1), s2 = elements_to_state(e2);
  const PairStart start{s1.r, s1.v, s2.r, s2.v, 0.0, {PowerTerm{1.0, 1e-6}}, true, true};
  EXPECT_NEAR(mean_relative_eccentricity(start).norm(), 0.02, 1e-12);
  const ThetaPrediction p = predict_theta(start);
  EXPECT_TRUE(p.valid) << p.reason;
  EXPECT_NEAR(std::cos(p.phase_w0_rad), -1.0, 1e-12);  // w0 = pi: satellite 1 at pericentre
  PairStart none = start;
  none.terms.clear();
  EXPECT_FALSE(predict_theta(none).valid);
}

}  // namespace
}  // namespace ff::theory
